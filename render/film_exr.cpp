// The film's EXR (see film.h), written and read through OpenEXR directly (core/exr_io.h), not
// OpenImageIO: an EXR-only render never loads the media module and its libraries (~125 MB of
// resident pages once loaded, docs/rendering.md "Memory"). The files are those OpenImageIO
// wrote before, byte for byte: the same channels, ZIP, the film's metadata as string
// attributes, ImageDescription under OpenEXR's name `comments` and an empty `capDate`
// (OpenImageIO's DateTime, left empty so files are identical between runs).
#include <cstddef>
#include <utility>

#include "core/error.h"
#include "core/exr_io.h"
#include "render/film.h"

namespace wc {

namespace fs = std::filesystem;

namespace {
// OpenImageIO's names of the standard EXR attributes the film's metadata may use.
std::string exr_attribute_name(const std::string& name) {
  if (name == "ImageDescription") return "comments";
  if (name == "DateTime") return "capDate";
  return name;
}
constexpr const char* kSettingsKey = "watercast:settings";
constexpr const char* kSettingsTag = "watercast settings ";
}  // namespace

void write_film_exr(const Film& film, const fs::path& file, bool half) {
  if (film.width() <= 0 || film.height() <= 0) throw Error(file.string() + ": empty image");
  const ChannelType t = half ? ChannelType::Half : ChannelType::Float;
  const auto ch = [&](const char* name, const float* base, std::size_t stride) {
    return ExrStridedChannel{name, base, stride, t};
  };
  static_assert(sizeof(Rgb) == 3 * sizeof(float) && sizeof(Vec3f) == 3 * sizeof(float) &&
                sizeof(Vec2f) == 2 * sizeof(float));
  const float* b = &film.beauty.data()->x;
  const float* n = &film.normal.data()->x;
  const float* al = &film.albedo.data()->x;
  const float* m = &film.motion.data()->x;
  std::vector<ExrStridedChannel> channels = {ch("R", b, 3),
                                             ch("G", b + 1, 3),
                                             ch("B", b + 2, 3),
                                             ch("A", film.alpha.data(), 1),
                                             ch("Z", film.z.data(), 1),
                                             ch("N.X", n, 3),
                                             ch("N.Y", n + 1, 3),
                                             ch("N.Z", n + 2, 3),
                                             ch("albedo.R", al, 3),
                                             ch("albedo.G", al + 1, 3),
                                             ch("albedo.B", al + 2, 3),
                                             ch("foam", film.foam.data(), 1),
                                             ch("motion.X", m, 2),
                                             ch("motion.Y", m + 1, 2)};
  // render.adaptive: the samples per pixel, always float (exact counts past half's 2048).
  if (!film.samples.empty())
    channels.push_back(ExrStridedChannel{"samples", film.samples.data(), 1, ChannelType::Float});
  std::vector<std::pair<std::string, std::string>> strings = {{"capDate", ""}};
  for (const auto& [k, v] : film.metadata) strings.emplace_back(exr_attribute_name(k), v);
  const auto it = film.metadata.find(kSettingsKey);
  if (it != film.metadata.end()) strings.emplace_back("comments", kSettingsTag + it->second);
  write_exr(file, film.width(), film.height(), channels, strings, ExrCompression::Zip);
}

std::string read_exr_settings_hash(const fs::path& file) {
  ExrImage img;
  try {
    img = read_exr(file);  // every pixel: a file cut short is not complete
  } catch (const Error&) {
    return "";
  }
  const auto it = img.strings.find(kSettingsKey);
  if (it != img.strings.end()) return it->second;
  const auto c = img.strings.find("comments");
  if (c != img.strings.end() && c->second.rfind(kSettingsTag, 0) == 0)
    return c->second.substr(std::string(kSettingsTag).size());
  return "";
}

}  // namespace wc
