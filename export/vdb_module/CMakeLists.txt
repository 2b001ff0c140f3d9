# watercast_vdb.so (export/vdb_module.h, docs/startup.md): the OpenVDB grids and file of
# `--to vdb`, opened with dlopen on the first VDB frame so that no other command loads
# OpenVDB. Beside the executable (bin/); it links nothing of the program.
add_library(watercast_vdb MODULE vdb_entry.cpp vdb_water.cpp)
# Default visibility, as OpenVDB's own code is built: its header templates' static members
# (tree type names, registries) must be the same objects in the module and in libopenvdb,
# which binds them to the module's copies (hidden inlines crash openvdb::initialize()).
set_target_properties(watercast_vdb PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_include_directories(watercast_vdb PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(watercast_vdb PRIVATE OpenVDB::openvdb)
# Every symbol resolved at link time (nothing expected from the program). Not in sanitized
# builds: clang leaves a shared object's sanitizer symbols to the executable's runtime.
if(NOT WATERCAST_SANITIZE AND NOT WATERCAST_FUZZ AND NOT WATERCAST_TSAN)
  target_link_options(watercast_vdb PRIVATE -Wl,--no-undefined)
endif()
