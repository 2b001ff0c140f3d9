# watercast_media.so (core/media.h, docs/startup.md): the code that needs OpenImageIO or
# OpenCV, whose ~250 shared libraries would otherwise load at every start. A MODULE opened
# with dlopen on first use, from the folder of the running executable (bin/, beside
# watercast and the test programs). It links nothing of the program: plain data crosses.
add_library(watercast_media MODULE media_module.cpp media_images.cpp media_video.cpp)
set_target_properties(watercast_media PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(watercast_media PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(watercast_media PRIVATE OpenImageIO::OpenImageIO opencv_core
                      opencv_imgproc opencv_videoio)
# Every symbol resolved at link time (nothing expected from the program). Not in sanitized
# builds: clang leaves a shared object's sanitizer symbols to the executable's runtime.
if(NOT WATERCAST_SANITIZE AND NOT WATERCAST_FUZZ AND NOT WATERCAST_TSAN)
  target_link_options(watercast_media PRIVATE -Wl,--no-undefined)
endif()

# watercast_video.so (core/media_libav.h): recon's video decoding through FFmpeg's libraries
# alone (~0.03 s to load against the media module's 0.35-0.45 s), opened on the first video.
find_package(PkgConfig REQUIRED)
pkg_check_modules(WATERCAST_LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale
                  libavutil)
add_library(watercast_video MODULE video_libav.cpp)
set_target_properties(watercast_video PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(watercast_video PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(watercast_video PRIVATE PkgConfig::WATERCAST_LIBAV)
if(NOT WATERCAST_SANITIZE AND NOT WATERCAST_FUZZ AND NOT WATERCAST_TSAN)
  target_link_options(watercast_video PRIVATE -Wl,--no-undefined)
endif()
