file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(watercast ${app_srcs})
target_link_libraries(watercast PRIVATE watercast_core watercast_recon watercast_author
                      watercast_render watercast_export CLI11::CLI11)
target_include_directories(watercast PRIVATE ${PROJECT_SOURCE_DIR})
