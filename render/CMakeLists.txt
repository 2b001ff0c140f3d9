# Textures and the film's files go through OpenImageIO in the media module (core/media.h);
# the tests read and write images with OpenImageIO themselves.
watercast_module(render DEPS watercast_author embree TBB::tbb
                 TEST_DEPS OpenImageIO::OpenImageIO)
