watercast_module(author DEPS watercast_core watercast_recon watercast_opensubdiv TEST_DEPS ${OpenCV_LIBS})
