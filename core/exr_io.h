// OpenEXR reading and writing of named float/half channels of one W×H image.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/field.h"

namespace wc {

enum class ChannelType { Float, Half };

struct ExrChannelOut {
  std::string name;
  const Field* field;
  ChannelType type = ChannelType::Float;
};

// Lossless EXR compressions offered for written files. Measured on recon's 352x288 patch
// frames (5 channels): RLE is 17 % smaller than none (mostly the foam channel) for ~3 ms of
// CPU a frame; ZIP 2 % smaller than RLE at ten times its CPU (docs/recon.md, speed).
enum class ExrCompression { None, Rle, Zip };
// "none", "rle", "zip" (a UsageError names `what` otherwise), and back.
ExrCompression parse_exr_compression(const std::string& name, const std::string& what);
std::string exr_compression_name(ExrCompression c);

// Writes the channels (all the same size) to `path`. Not atomic by itself: callers write to an
// AtomicFile's temp().
void write_exr(const std::filesystem::path& path, const std::vector<ExrChannelOut>& channels,
               ExrCompression compression = ExrCompression::Rle);

// One channel of an interleaved float image: pixel (x, y) at base[(y * width + x) * stride].
// The file stores it as float or half (converted by Imath's half(float), nearest even).
struct ExrStridedChannel {
  std::string name;
  const float* base = nullptr;
  std::size_t stride = 1;  // floats from one pixel to the next
  ChannelType type = ChannelType::Float;
};

// Writes a width×height image of the channels (scanlines in increasing y) with the header's
// string attributes (name, value: OpenEXR's `string` type). Not atomic by itself: callers write
// to an AtomicFile's temp(). render's film (render/film_exr.cpp) writes its beauty and AOVs so.
void write_exr(const std::filesystem::path& path, int width, int height,
               const std::vector<ExrStridedChannel>& channels,
               const std::vector<std::pair<std::string, std::string>>& strings,
               ExrCompression compression);

struct ExrImage {
  int width = 0, height = 0;
  std::map<std::string, Field> channels;       // every channel converted to float
  std::map<std::string, ChannelType> types;    // the stored type of each
  std::map<std::string, std::string> strings;  // the header's attributes of type string
};

// What to read: `check_size(w, h)`, when given, runs on the header's size before any pixel
// memory is taken (a reader that knows the size refuses a hostile header claiming 16384^2
// pixels without allocating for it); `channels`, when not empty, names the channels to read
// (the others are skipped, not allocated; a named one that is missing is simply absent).
struct ExrReadOptions {
  std::function<void(int width, int height)> check_size;
  std::vector<std::string> channels;
};

// Reads every channel (or those named). Throws Error naming the file when it is missing or not
// an EXR.
ExrImage read_exr(const std::filesystem::path& path, const ExrReadOptions& options = {});

}  // namespace wc
