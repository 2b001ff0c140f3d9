watercast_module(render DEPS watercast_author embree tinyobjloader::tinyobjloader
                 OpenImageIO::OpenImageIO TBB::tbb)
