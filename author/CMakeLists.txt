watercast_module(author DEPS watercast_core watercast_opensubdiv TEST_DEPS ${OpenCV_LIBS})
