cmake_minimum_required(VERSION 3.20)
project(watercast VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(WATERCAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WATERCAST_TSAN "Build with ThreadSanitizer" OFF)
option(WATERCAST_TESTS "Build the tests" ON)
option(WATERCAST_BENCH "Build the benchmarks" ON)
option(WATERCAST_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# AVX2 (without FMA, so every float result is the same as the SSE2 build's) for the mass-flow
# stencils, when the build machine runs AVX2 code: ~15 % off recon's velocity stage. The
# binary then needs an AVX2 CPU, like the machine that built it (docs/recon.md, speed).
option(WATERCAST_AVX2 "Compile the flow stencils for AVX2 when the build machine has it" ON)
if(WATERCAST_AVX2)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -mavx2)
  check_cxx_source_runs("
    #include <immintrin.h>
    int main() {
      if (!__builtin_cpu_supports(\"avx2\")) return 1;
      volatile float a[8] = {1, 2, 3, 4, 5, 6, 7, 8};
      __m256 v = _mm256_loadu_ps((const float*)a);
      v = _mm256_add_ps(v, v);
      float o[8];
      _mm256_storeu_ps(o, v);
      return o[7] == 16.0f ? 0 : 1;
    }" WATERCAST_HAVE_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
endif()

add_compile_options(-Wall -Wextra)
if(WATERCAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WATERCAST_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WATERCAST_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Where the shared test data lives (../shared/data beside the checkout).
set(WATERCAST_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Shared test data")

include(cmake/Dependencies.cmake)

# Each module is one library whose sources are the module's *.cpp files
# (tests are the *_test.cpp files beside them). See cmake/Module.cmake.
include(cmake/Module.cmake)
if(WATERCAST_TESTS)
  enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(recon)
add_subdirectory(author)
add_subdirectory(render)
add_subdirectory(export)
add_subdirectory(apps)

if(WATERCAST_TESTS)
  add_subdirectory(tests)
  add_subdirectory(tests/fuzz)
endif()
if(WATERCAST_BENCH)
  add_subdirectory(bench)
endif()
