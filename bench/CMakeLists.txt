file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(b ${bench_srcs})
  get_filename_component(n ${b} NAME_WE)
  add_executable(${n} ${b})
  target_link_libraries(${n} PRIVATE watercast_core watercast_recon watercast_author watercast_render
                        benchmark::benchmark ${OpenCV_LIBS})  # flow, recon, extend: OpenCV baselines
  if(n STREQUAL "export_bench")
    target_link_libraries(${n} PRIVATE watercast_export)
  endif()
  target_compile_definitions(${n} PRIVATE WATERCAST_SHARED_DATA="${WATERCAST_SHARED_DATA}")
endforeach()
