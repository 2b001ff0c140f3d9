watercast_module(recon DEPS watercast_core ${OpenCV_LIBS} Eigen3::Eigen)
