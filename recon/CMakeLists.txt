# Video goes through the media module (core/media.h): recon links no OpenCV.
watercast_module(recon DEPS watercast_core Eigen3::Eigen)
# The mass-flow stencils (their sweeps are most of recon's CPU) for AVX2 where the build
# machine has it (top-level CMakeLists.txt, WATERCAST_AVX2): the same floats as the SSE2
# build (no FMA; GCC does not reorder float sums), measured bit-identical on the pot. Only
# these files (derivatives.cpp: the cube stencil mass_flow.cpp shares; cg_vectors.cpp: the
# conjugate gradients' vector operations; multigrid_transfer.cpp: the multigrid's restriction
# and prolongation; rebuild_heights.cpp: eq. 3.40; preprocess.cpp: the low-pass;
# sfs_tsai_shah.cpp: its explicit vector type takes the widest of the three): Eigen, in
# mass_flow_solver.cpp, picks other kernels (other roundings) with AVX.
# Where the build machine also runs AVX-512 (F, VL, BW, DQ), the same files use it with 512-bit
# vectors: each lane computes what it computed before (no FMA: -ffp-contract=off, as the ISO
# mode already implies), measured bit-identical on the pot and the lake clip
# (docs/recon_pipeline.md, "Speed"); the binary then needs such a CPU, like the one that built it.
if(WATERCAST_HAVE_AVX2)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx512f -mavx512vl -mavx512bw -mavx512dq")
  check_cxx_source_runs("
    #include <immintrin.h>
    int main() {
      if (!__builtin_cpu_supports(\"avx512f\") || !__builtin_cpu_supports(\"avx512vl\") ||
          !__builtin_cpu_supports(\"avx512bw\") || !__builtin_cpu_supports(\"avx512dq\"))
        return 1;
      volatile float a[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
      __m512 v = _mm512_loadu_ps((const float*)a);
      v = _mm512_add_ps(v, v);
      float o[16];
      _mm512_storeu_ps(o, v);
      return o[15] == 32.0f ? 0 : 1;
    }" WATERCAST_HAVE_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
  if(WATERCAST_HAVE_AVX512)
    set(flow_simd -mavx512f -mavx512vl -mavx512bw -mavx512dq -mprefer-vector-width=512)
  else()
    set(flow_simd -mavx2)
  endif()
  set_source_files_properties(mass_flow.cpp derivatives.cpp cg_vectors.cpp multigrid_transfer.cpp
                              rebuild_heights.cpp preprocess.cpp sfs_tsai_shah.cpp
                              PROPERTIES COMPILE_OPTIONS "${flow_simd};-ffp-contract=off")
endif()
