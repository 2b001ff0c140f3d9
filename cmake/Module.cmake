# watercast_module(NAME DEPS...): library watercast_NAME from NAME/*.cpp minus *_test.cpp,
# public include root = the source tree top (so code includes "core/field.h"), and a test
# executable NAME_tests from NAME/*_test.cpp when there are any.
function(watercast_module name)
  cmake_parse_arguments(M "" "" "DEPS;PRIVATE_DEPS;TEST_DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  if(tests)
    list(REMOVE_ITEM srcs ${tests})
  endif()
  if(srcs)
    add_library(watercast_${name} STATIC ${srcs})
    target_include_directories(watercast_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(watercast_${name} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  else()  # a module with no code yet
    add_library(watercast_${name} INTERFACE)
    target_include_directories(watercast_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(watercast_${name} INTERFACE ${M_DEPS})
  endif()
  if(WATERCAST_TESTS AND tests)
    add_executable(${name}_tests ${tests})
    target_link_libraries(${name}_tests PRIVATE watercast_${name} ${M_TEST_DEPS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name}_tests PRIVATE
      WATERCAST_SHARED_DATA="${WATERCAST_SHARED_DATA}"
      WATERCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    include(GoogleTest)
    gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "WATERCAST_SHARED_DATA=${WATERCAST_SHARED_DATA}")
  endif()
endfunction()
