# Fuzz targets. In the ordinary build each target is linked with replay_main.cpp and CTest
# replays its seed corpus and kept crashers (tests/fuzz/corpus/<target>/). With
# -DWATERCAST_FUZZ=ON and clang, real libFuzzer binaries <target>_fuzzer are built
# (scripts/fuzz runs them).
# Targets and the libraries each needs (scene_json: the scene parser in author/; obj_model:
# the OBJ/MTL reader in core/).
set(fuzz_targets patch_json patch_frame scene_json obj_model)
set(fuzz_libs_patch_json watercast_core)
set(fuzz_libs_patch_frame watercast_core)
set(fuzz_libs_scene_json watercast_author watercast_core)
set(fuzz_libs_obj_model watercast_core)
foreach(t ${fuzz_targets})
  if(WATERCAST_FUZZ)
    add_executable(${t}_fuzzer ${t}_fuzz.cpp)
    target_compile_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${t}_fuzzer PRIVATE ${fuzz_libs_${t}})
    target_include_directories(${t}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  endif()
  add_executable(${t}_replay ${t}_fuzz.cpp replay_main.cpp)
  target_link_libraries(${t}_replay PRIVATE ${fuzz_libs_${t}})
  target_include_directories(${t}_replay PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME fuzz_replay.${t} COMMAND ${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
endforeach()
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE watercast_core)
