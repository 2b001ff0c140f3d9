watercast_module(core
  DEPS TBB::tbb OpenEXR::OpenEXR Imath::Imath OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
