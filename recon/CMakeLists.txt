# Video goes through the media module (core/media.h): recon links no OpenCV.
watercast_module(recon DEPS watercast_core Eigen3::Eigen)
# The mass-flow stencils (their sweeps are most of recon's CPU) for AVX2 where the build
# machine has it (top-level CMakeLists.txt, WATERCAST_AVX2): the same floats as the SSE2
# build (no FMA; GCC does not reorder float sums), measured bit-identical on the pot. Only
# these files (derivatives.cpp: the cube stencil mass_flow.cpp shares; cg_vectors.cpp: the
# conjugate gradients' vector operations): Eigen, in mass_flow_solver.cpp, picks other kernels (other roundings) with AVX.
if(WATERCAST_HAVE_AVX2)
  set_source_files_properties(mass_flow.cpp derivatives.cpp cg_vectors.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
endif()
