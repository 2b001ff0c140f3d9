# Fuzz targets. In the ordinary build each target is linked with replay_main.cpp and CTest
# replays its seed corpus and kept crashers (tests/fuzz/corpus/<target>/). With
# -DWATERCAST_FUZZ=ON and clang, real libFuzzer binaries <target>_fuzzer are built
# (scripts/fuzz runs them).
set(fuzz_targets patch_json patch_frame)
foreach(t ${fuzz_targets})
  if(WATERCAST_FUZZ)
    add_executable(${t}_fuzzer ${t}_fuzz.cpp)
    target_compile_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${t}_fuzzer PRIVATE watercast_core)
  endif()
  add_executable(${t}_replay ${t}_fuzz.cpp replay_main.cpp)
  target_link_libraries(${t}_replay PRIVATE watercast_core)
  target_include_directories(${t}_replay PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME fuzz_replay.${t} COMMAND ${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
endforeach()
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE watercast_core)
