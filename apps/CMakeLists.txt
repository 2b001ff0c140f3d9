# The farm (docs/farm.md), above the modules it drives: the Slurm array script and the --wait
# report (farm_script, farm_report), the export targets' tasks (farm_export) and Slurm's
# commands (farm_slurm), a library of the program's; farm_tests from apps/farm_*_test.cpp.
file(GLOB farm_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/farm_*.cpp)
file(GLOB farm_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/farm_*_test.cpp)
list(REMOVE_ITEM farm_srcs ${farm_tests})
add_library(watercast_farm STATIC ${farm_srcs})
target_include_directories(watercast_farm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(watercast_farm PUBLIC watercast_core watercast_author watercast_export)
if(WATERCAST_TESTS AND farm_tests)
  add_executable(farm_tests ${farm_tests})
  target_link_libraries(farm_tests PRIVATE watercast_farm GTest::gtest GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(farm_tests DISCOVERY_TIMEOUT 60)
endif()

# The program: one file per verb (verb_<name>.cpp) and main.cpp.
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM app_srcs ${farm_srcs} ${farm_tests})
add_executable(watercast ${app_srcs})
target_link_libraries(watercast PRIVATE watercast_core watercast_recon watercast_author
                      watercast_render watercast_export watercast_farm CLI11::CLI11)
target_include_directories(watercast PRIVATE ${PROJECT_SOURCE_DIR})
