# export/ reads the scene's render settings and set (author/render_settings.h,
# author/scene_set.h) and OBJ models (core/obj_model.h) as the renderer does, without it. The
# tests use real footage through author/test_water.h (OpenCV).
# OpenVDB only in watercast_vdb.so (vdb_module/, export/vdb_module.h); the tests read the
# written grids with OpenVDB themselves.
watercast_module(export DEPS watercast_author
                 TEST_DEPS ${OpenCV_LIBS} OpenVDB::openvdb)
add_subdirectory(vdb_module)
add_dependencies(watercast_export watercast_vdb)
