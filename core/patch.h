// A water patch on disk (docs/formats.md): a folder with patch.json and frame.####.exr,
// read and written one frame at a time so no stage holds a whole clip.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/exr_io.h"
#include "core/field.h"
#include "core/json_io.h"

namespace wc {

// The five fields of one frame. Heights in normalised units, velocities in pixels per frame,
// foam opacity 0..1.
struct PatchFrame {
  Field height, sfs, u, v, foam;
  PatchFrame() = default;
  PatchFrame(int w, int h) : height(w, h), sfs(w, h), u(w, h), v(w, h), foam(w, h) {}
  int width() const { return height.width(); }
  int rows() const { return height.height(); }
};

// Bytes a reader needs per pixel of a frame: five float channels, twice (the frame and the
// buffer it is read into).
inline constexpr double kPatchFrameBytesPerPixel = 2 * 5 * sizeof(float);

struct PatchInfo {
  int width = 0, height = 0, frames = 0;
  double fps = 25.0;
  Json source = Json::object();  // where the patch came from (video, roi, frames...)
  std::string method;  // basic | advection | multilayer | multilayer-sum | horn-schunck | nakajima
  Json parameters = Json::object();     // every parameter the method used
  std::vector<double> ed_per_frame;     // eq. 3.46, one per frame
  double seconds = 0.0;                 // wall time of the reconstruction
  Json extra_metrics = Json::object();  // further metrics (kept on round trip)
};

Json patch_info_to_json(const PatchInfo& info);
// Validates; errors name `file` and the field ("p/patch.json: width: expected an integer").
PatchInfo patch_info_from_json(const Json& j, const std::string& file);

std::filesystem::path patch_frame_path(const std::filesystem::path& dir, int frame);

// Writes one frame's EXR (float height, sfs, vel.u, vel.v; half foam) atomically. Patch frames
// are working data read back by author and view: uncompressed by default, the fastest to
// write and to read (RLE would make them 17 % smaller for ~40 % of recon's write stage).
void write_patch_frame(const std::filesystem::path& path, const PatchFrame& f,
                       ExrCompression compression = ExrCompression::None);
// The same from fields held elsewhere (recon writes its frames without copying them).
void write_patch_frame(const std::filesystem::path& path, const Field& height, const Field& sfs,
                       const Field& u, const Field& v, const Field& foam,
                       ExrCompression compression = ExrCompression::None);
// Reads and checks one frame: size as expected, all five channels, every value finite.
PatchFrame read_patch_frame(const std::filesystem::path& path, int width, int height);

// Reads a patch folder lazily.
class PatchReader {
 public:
  explicit PatchReader(const std::filesystem::path& dir);
  const PatchInfo& info() const { return info_; }
  const std::filesystem::path& dir() const { return dir_; }
  PatchFrame frame(int t) const;  // t in 1..frames

 private:
  std::filesystem::path dir_;
  PatchInfo info_;
};

// Writes a patch folder: frames go into a hidden temporary folder, finish() writes
// patch.json and renames the folder into place. Destroyed unfinished, it leaves nothing.
class PatchWriter {
 public:
  PatchWriter(const std::filesystem::path& dir, int width, int height);
  void write(int t, const PatchFrame& f);
  void finish(PatchInfo info);
  const std::filesystem::path& temp_dir() const { return out_.temp(); }

 private:
  AtomicDir out_;
  int width_, height_;
  int written_ = 0;
};

}  // namespace wc
