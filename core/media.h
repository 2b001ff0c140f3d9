// The media module (docs/startup.md): everything that needs OpenImageIO or OpenCV — images in
// formats other than PNG and EXR, texture and HDRI files, the film's output, video decoding
// and encoding — lives in watercast_media.so beside the executable and is opened (dlopen) on
// first use. Debian's OpenImageIO and OpenCV pull in ~250 shared libraries (GDAL, GStreamer,
// HDF5, Poppler, ...) whose loading took ~0.4 s of every command's start; commands that do not
// touch such media (`--help`, `flow` and `sfs` on PNG/EXR frames, `author`, `export`) no longer
// pay for it. PNG and EXR, the hot paths, are read and written through libpng and OpenEXR
// directly (core/image_io_png.h, core/exr_io.h).
//
// The interface is plain data (no wc:: types) so that the module links nothing of the program:
// errors come back as statuses and messages, and the callers (core/image_io.cpp,
// recon/video_reader.cpp, render/texture.cpp, render/film.cpp) turn them into wc::Error.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace wc::media {

// Sample types (OpenImageIO's TypeDesc base types that matter here; the rest are Other).
enum class PixelType { UInt8, UInt16, Int8, Int16, Half, Float, Other };

struct ImageSpec {
  int width = 0, height = 0, channels = 0;
  PixelType type = PixelType::Float;       // read: the file's sample type; write: the file's
  std::vector<std::string> channel_names;  // write: empty for the format's defaults
  int alpha_channel = -1, z_channel = -1;  // write: -1 for OpenImageIO's default
  bool unassociated_alpha = false;         // write: colour not multiplied by alpha (PNG/TIFF)
  // String metadata, in the order written (read: those asked for, "" where absent).
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string attribute(const std::string& name) const {
    for (const auto& [k, v] : attributes)
      if (k == name) return v;
    return "";
  }
};

enum class ReadStatus {
  Ok,
  NotImage,  // no reader takes the file, or it does not open
  IsVideo,   // a movie (refused before OpenImageIO's FFmpeg reader opens it)
  BadSize,   // no pixels, or more than ReadRequest::max_pixels
  Corrupt    // the header opened but the pixels could not all be read
};

struct ReadRequest {
  bool pixels = true;     // false: the header only
  bool keep_8bit = true;  // an 8-bit file's samples as bytes (ImageRead::u8), else floats
  long long max_pixels = 1ll << 28;
  std::vector<std::string> attributes;  // string attributes to return (ImageSpec::attributes)
};

struct ImageRead {
  ReadStatus status = ReadStatus::NotImage;
  ImageSpec spec;
  std::vector<std::uint8_t> u8;  // 8-bit file and keep_8bit: w*h*channels bytes
  std::vector<float> f32;        // otherwise: w*h*channels floats (integers scaled to [0,1])
};

enum class WriteStatus { Ok, UnknownFormat, Failed };
struct WriteResult {
  WriteStatus status = WriteStatus::Failed;
  std::string message;  // OpenImageIO's error text when not Ok
};

// Facts about an open video: OpenCV's capture properties as it gives them (0 where it does not
// say; the caller checks them for sense).
struct VideoProps {
  double width = 0, height = 0, frame_count = 0, fps = 0;
  std::string backend;
};

// One decoded frame, valid until the decoder's next call: 8-bit, 1 (grey) or 3 (BGR)
// channels, `step` bytes a row. channels == 0: a pixel format other than those.
struct FrameView {
  int width = 0, height = 0, channels = 0;
  std::size_t step = 0;
  const std::uint8_t* data = nullptr;
};

class VideoDecoder {
 public:
  virtual ~VideoDecoder() = default;
  virtual bool grab() = 0;                // decode the next frame and drop it; false at the end
  virtual bool read(FrameView& out) = 0;  // decode the next frame; false at the end
};

class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  virtual void write_grey(const std::uint8_t* pixels) = 0;  // width*height bytes
  virtual void close() = 0;
};

class Module {
 public:
  virtual ImageRead read_image(const std::string& path, const ReadRequest& request) const = 0;
  // `data` holds w*h*channels samples of `data_type`; the file's type is spec.type; the format
  // is chosen by the path's extension.
  virtual WriteResult write_image(const std::string& path, const ImageSpec& spec,
                                  PixelType data_type, const void* data) const = 0;
  // Null when no decoder opens the file (FFmpeg, then GStreamer).
  virtual std::unique_ptr<VideoDecoder> open_video(const std::string& path,
                                                   VideoProps& props) const = 0;
  // A lossless FFV1 video (grey frames stored as BGR); null when it cannot be created.
  virtual std::unique_ptr<VideoEncoder> create_ffv1_video(const std::string& path, int width,
                                                          int height, double fps) const = 0;

 protected:
  ~Module() = default;
};

// The module's one exported symbol; the number is bumped whenever this interface changes, so
// a stale module from an older build is reported instead of called.
#define WATERCAST_MEDIA_ENTRY "watercast_media_module_v1"
using MediaEntry = const Module* (*)();  // extern "C" in the module

// The module, opened on the first call (core/media_loader.h): WATERCAST_MEDIA_MODULE when set,
// else watercast_media.so in the folder of the running executable. `purpose` ("to read
// videos") completes the one-line wc::Error thrown when it cannot be loaded.
const Module& module(const char* purpose);

// Where module() looks (for messages and tests).
std::string module_path();

// module().read_image of `path`, its status turned into the one-line wc::Error every reader
// gives ("PATH: not a readable image", "...: truncated or corrupt image", ...); `video_note`
// ends the message for a movie (e.g. " (recon reads videos)").
ImageRead read_image_file(const std::string& path, const ReadRequest& request,
                          const char* video_note = "");

}  // namespace wc::media
