# COST: a fresh clone has no timings yet, and ctest -j starts the costliest tests first; the
# scripts (tens of seconds to two minutes each, most of the suite's time) are given rough
# costs so they do not end up last, leaving one core idle at the end of CI.
# Integration tests: shell scripts under tests/cli/ drive the real program, each one a CTest
# test named cli.<script>. They get WATERCAST (the program), SHARED_DATA and SOURCE_DIR.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${cli_tests})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli.${n} COMMAND bash ${t})
  set_tests_properties(cli.${n} PROPERTIES
    ENVIRONMENT "WATERCAST=$<TARGET_FILE:watercast>;SHARED_DATA=${WATERCAST_SHARED_DATA};SOURCE_DIR=${PROJECT_SOURCE_DIR};BUILD_DIR=${CMAKE_BINARY_DIR}"
    TIMEOUT 600 COST 40 SKIP_RETURN_CODE 77)  # 77: only cli.memory_recon under ASan (docs/reliability.md)
endforeach()

# The bad-input matrix (tests/bad_input/*.sh, docs/reliability.md): each script a CTest test
# bad_input.<script>, with the same environment as the CLI tests.
file(GLOB bad_input_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/*.sh)
foreach(t ${bad_input_tests})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME bad_input.${n} COMMAND bash ${t})
  set_tests_properties(bad_input.${n} PROPERTIES
    ENVIRONMENT "WATERCAST=$<TARGET_FILE:watercast>;SHARED_DATA=${WATERCAST_SHARED_DATA};SOURCE_DIR=${PROJECT_SOURCE_DIR};BUILD_DIR=${CMAKE_BINARY_DIR}"
    TIMEOUT 900 COST 100)
endforeach()

# The Mozart SFS check against independently rendered ground truth (scripts/mozart_sfs_check.py:
# numpy re-implementation of the reflectance map and the Tsai-Shah update, compared with
# `watercast sfs`). Debian's python3 with python3-numpy (scripts/setup): missing, it fails.
add_test(NAME scripts.mozart_sfs_check
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/mozart_sfs_check.py
          ${WATERCAST_SHARED_DATA} --watercast $<TARGET_FILE:watercast>)
set_tests_properties(scripts.mozart_sfs_check PROPERTIES TIMEOUT 600 COST 20)
