# export/ reads the scene's render settings, set and OBJ models through render/
# (render_settings.h, scene_set.h, obj_model.h). The tests use real footage through
# author/test_water.h (OpenCV).
# OpenVDB only in watercast_vdb.so (vdb_module/, export/vdb_module.h); the tests read the
# written grids with OpenVDB themselves.
watercast_module(export DEPS watercast_author watercast_render
                 TEST_DEPS ${OpenCV_LIBS} OpenVDB::openvdb)
add_subdirectory(vdb_module)
add_dependencies(watercast_export watercast_vdb)
