# Every dependency of the design, found once here; modules only link the targets.
# Debian 12 quirks (see docs/architecture.md):
#  - OpenSubdiv's CMake config names static libraries Debian does not ship: use find_library.
#  - OpenVDB ships only FindOpenVDB.cmake (with its own FindTBB/FindOpenEXR beside it), so the
#    config-mode packages are found first and the OpenVDB folder is appended last.
find_package(Threads REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)
find_package(PNG REQUIRED)  # core/image_io_png.cpp: PNG without OpenImageIO (docs/startup.md)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)  # Debian libtinyobjloader-dev: core/obj_model.h reads OBJ/MTL
find_package(Eigen3 CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio video imgcodecs calib3d)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

find_library(OSD_CPU_LIBRARY osdCPU REQUIRED)
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
add_library(watercast_opensubdiv INTERFACE)
target_link_libraries(watercast_opensubdiv INTERFACE ${OSD_CPU_LIBRARY})
target_include_directories(watercast_opensubdiv SYSTEM INTERFACE ${OSD_INCLUDE_DIR})

foreach(dir /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB /usr/lib/x86_64-linux-gnu/cmake/OpenVDB
            /usr/lib/aarch64-linux-gnu/cmake/OpenVDB /usr/local/lib/cmake/OpenVDB)
  if(EXISTS ${dir}/FindOpenVDB.cmake)
    list(APPEND CMAKE_MODULE_PATH ${dir})
    break()
  endif()
endforeach()
find_package(OpenVDB REQUIRED)

if(WATERCAST_TESTS)
  find_package(GTest REQUIRED)
endif()
if(WATERCAST_BENCH)
  find_package(benchmark CONFIG REQUIRED)
endif()
