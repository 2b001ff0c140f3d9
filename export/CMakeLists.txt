# export/ reads the scene's render settings, set and OBJ models through render/
# (render_settings.h, scene_set.h, obj_model.h). The tests use real footage through
# author/test_water.h (OpenCV).
watercast_module(export DEPS watercast_author watercast_render OpenVDB::openvdb
                 OpenImageIO::OpenImageIO TEST_DEPS ${OpenCV_LIBS})
