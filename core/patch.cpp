#include "core/patch.h"

#include <cmath>
#include <system_error>

#include "core/error.h"
#include "core/exr_io.h"
#include "core/frame_range.h"
#include "core/input_file.h"
#include "core/limits.h"

namespace wc {

namespace fs = std::filesystem;

Json patch_info_to_json(const PatchInfo& info) {
  Json metrics = info.extra_metrics.is_object() ? info.extra_metrics : Json::object();
  metrics["ed_per_frame"] = info.ed_per_frame;
  metrics["seconds"] = info.seconds;
  return Json{{"format", "watercast-patch"},   {"version", 1},
              {"width", info.width},           {"height", info.height},
              {"frames", info.frames},         {"fps", info.fps},
              {"source", info.source},         {"method", info.method},
              {"parameters", info.parameters}, {"metrics", metrics}};
}

PatchInfo patch_info_from_json(const Json& j, const std::string& file) {
  JsonView v(j, file);
  v.expect_object();
  v.allow_keys({"format", "version", "width", "height", "frames", "fps", "source", "method",
                "parameters", "metrics"});
  if (v.at("format").string() != "watercast-patch")
    v.at("format").fail("expected \"watercast-patch\"");
  if (v.at("version").integer() != 1) v.at("version").fail("unsupported version (expected 1)");
  PatchInfo info;
  info.width = v.at("width").integer(1, 1 << 15);
  info.height = v.at("height").integer(1, 1 << 15);
  info.frames = v.at("frames").integer(1, 1 << 20);
  info.fps = v.at("fps").number(1e-3, 1e4);
  if (v.has("source")) info.source = v.at("source").raw();
  if (v.has("method")) info.method = v.at("method").string();
  if (v.has("parameters")) {
    v.at("parameters").expect_object();
    info.parameters = v.at("parameters").raw();
  }
  if (v.has("metrics")) {
    const JsonView m = v.at("metrics");
    m.expect_object();
    info.extra_metrics = m.raw();
    info.extra_metrics.erase("ed_per_frame");
    info.extra_metrics.erase("seconds");
    if (m.has("ed_per_frame")) {
      const JsonView ed = m.at("ed_per_frame");
      for (std::size_t i = 0; i < ed.size(); ++i) info.ed_per_frame.push_back(ed.at(i).number());
      if (int(info.ed_per_frame.size()) != info.frames)
        ed.fail("has " + std::to_string(info.ed_per_frame.size()) + " values for " +
                std::to_string(info.frames) + " frames");
    }
    if (m.has("seconds")) info.seconds = m.at("seconds").number();
  }
  return info;
}

fs::path patch_frame_path(const fs::path& dir, int frame) {
  return dir / expand_frame_pattern("frame.####.exr", frame);
}

void write_patch_frame(const fs::path& path, const PatchFrame& f, ExrCompression compression) {
  write_patch_frame(path, f.height, f.sfs, f.u, f.v, f.foam, compression);
}

void write_patch_frame(const fs::path& path, const Field& height, const Field& sfs, const Field& u,
                       const Field& v, const Field& foam, ExrCompression compression) {
  AtomicFile out(path);
  write_exr(out.temp(),
            {{"height", &height, ChannelType::Float},
             {"sfs", &sfs, ChannelType::Float},
             {"vel.u", &u, ChannelType::Float},
             {"vel.v", &v, ChannelType::Float},
             {"foam", &foam, ChannelType::Half}},
            compression);
  out.commit();
}

PatchFrame read_patch_frame(const fs::path& path, int width, int height) {
  ExrReadOptions read;
  read.check_size = [&](int w, int h) {  // before any pixel memory is taken
    if (w != width || h != height)
      throw Error(path.string() + ": frame is " + size_text(w, h) + ", patch.json says " +
                  size_text(width, height));
  };
  read.channels = {"height", "sfs", "vel.u", "vel.v", "foam"};
  ExrImage img = read_exr(path, read);
  PatchFrame f;
  const auto take = [&](const char* name, Field& dst) {
    auto it = img.channels.find(name);
    if (it == img.channels.end())
      throw Error(path.string() + ": missing channel " + std::string(name));
    dst = std::move(it->second);
    const auto bad = first_non_finite(dst);
    if (bad >= 0)
      throw Error(path.string() + ": channel " + name + " has a non-finite value at pixel (" +
                  std::to_string(bad % width) + "," + std::to_string(bad / width) + ")");
  };
  take("height", f.height);
  take("sfs", f.sfs);
  take("vel.u", f.u);
  take("vel.v", f.v);
  take("foam", f.foam);
  return f;
}

PatchReader::PatchReader(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    if (!ec) throw Error(dir.string() + ": no such patch folder");
    check_input_dir(dir, "a patch folder");  // a loop of links, permission: its reason
  }
  if (!fs::is_directory(dir, ec))
    throw Error(dir.string() + ": not a patch folder (expected a folder with patch.json)");
  const fs::path meta = dir / "patch.json";
  info_ = patch_info_from_json(read_json_file(meta), meta.string());
  // A frame and its EXR read buffer, before any is read (patch.json may claim 32768x32768).
  check_memory(meta.string() + ": a " + size_text(info_.width, info_.height) + " frame",
               double(info_.width) * info_.height * kPatchFrameBytesPerPixel);
  for (int t : {1, info_.frames})
    if (!fs::is_regular_file(patch_frame_path(dir, t), ec))
      throw Error(patch_frame_path(dir, t).string() + ": missing (patch.json says " +
                  std::to_string(info_.frames) + " frames)");
}

PatchFrame PatchReader::frame(int t) const {
  if (t < 1 || t > info_.frames)
    throw Error(dir_.string() + ": frame " + std::to_string(t) + " out of range 1-" +
                std::to_string(info_.frames));
  return read_patch_frame(patch_frame_path(dir_, t), info_.width, info_.height);
}

PatchWriter::PatchWriter(const fs::path& dir, int width, int height)
    : out_(dir), width_(width), height_(height) {}

void PatchWriter::write(int t, const PatchFrame& f) {
  if (f.width() != width_ || f.rows() != height_)
    throw Error("internal: patch frame " + std::to_string(t) + " has the wrong size");
  for (const Field* c : {&f.height, &f.sfs, &f.u, &f.v, &f.foam}) {
    if (!c->same_size(f.height))
      throw Error("internal: patch frame " + std::to_string(t) + " channels differ in size");
    const auto bad = first_non_finite(*c);
    if (bad >= 0)
      throw Error("frame " + std::to_string(t) + ": non-finite value at pixel (" +
                  std::to_string(bad % width_) + "," + std::to_string(bad / width_) + ")");
  }
  write_patch_frame(patch_frame_path(out_.temp(), t), f);
  written_ = std::max(written_, t);
}

void PatchWriter::finish(PatchInfo info) {
  info.width = width_;
  info.height = height_;
  if (info.frames == 0) info.frames = written_;
  write_json_file(out_.temp() / "patch.json", patch_info_to_json(info));
  out_.commit();
}

}  // namespace wc
