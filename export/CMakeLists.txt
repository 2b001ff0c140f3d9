# export/ reads the scene's render settings and set (author/render_settings.h,
# author/scene_set.h) and OBJ models (core/obj_model.h) as the renderer does, without it. The
# tests use real footage through author/test_water.h (OpenCV).
# OpenVDB only in watercast_vdb.so (vdb_module/, export/vdb_module.h); the tests read the
# written grids with OpenVDB themselves.
watercast_module(export DEPS watercast_author
                 TEST_DEPS watercast_render ${OpenCV_LIBS} OpenVDB::openvdb)
add_subdirectory(vdb_module)
add_dependencies(watercast_export watercast_vdb)
# load.py and watercast_look.py, the Blender scripts of `--to blender`, are Python files in the
# source tree embedded at build time (the program stays one file): blender_load_py.cpp
# includes export/NAME.inc, each file as a raw string literal, regenerated when it changes.
foreach(py load watercast_look)
  set(inc ${CMAKE_CURRENT_BINARY_DIR}/generated/export/${py}_py.inc)
  add_custom_command(
    OUTPUT ${inc}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/${py}.py -DOUT=${inc}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${py}.py ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "Embedding export/${py}.py"
    VERBATIM)
  target_sources(watercast_export PRIVATE ${inc})
endforeach()
target_include_directories(watercast_export PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
