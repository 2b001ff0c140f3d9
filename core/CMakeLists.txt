# OpenImageIO and OpenCV are not linked here: core/media.h opens them in watercast_media.so
# (media_module/) on first use; PNG and EXR go through libpng and OpenEXR (docs/startup.md).
# OBJ models (obj_model.h) through tinyobjloader: the renderer and the exporters read them.
watercast_module(core
  DEPS TBB::tbb OpenEXR::OpenEXR Imath::Imath PNG::PNG nlohmann_json::nlohmann_json
       tinyobjloader::tinyobjloader ${CMAKE_DL_LIBS})
add_subdirectory(media_module)
# Whatever links core finds the modules built beside it.
add_dependencies(watercast_core watercast_media watercast_video)
