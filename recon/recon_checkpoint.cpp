// Layout (little-endian, as the machine writes it): an 8-byte magic, uint64 length of the meta
// JSON, the JSON text, then blocks each prefixed by its uint64 byte count, then "WCEND\n\n\n".
#include "recon/recon_checkpoint.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/resume_dir.h"
#include "recon/recon_pipeline.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

constexpr char kClipMagic[8] = {'W', 'C', 'C', 'L', 'I', 'P', '0', '2'};
constexpr char kFlowMagic[8] = {'W', 'C', 'F', 'L', 'O', 'W', '0', '2'};
constexpr char kEnd[8] = {'W', 'C', 'E', 'N', 'D', '\n', '\n', '\n'};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Writes magic, meta and the blocks atomically.
class BlockWriter {
 public:
  BlockWriter(const fs::path& path, const char* magic, const Json& meta)
      : path_(path), out_(path), f_(std::fopen(out_.temp().c_str(), "wb")) {
    if (!f_) throw Error(path.string() + ": cannot write the checkpoint");
    put(magic, 8);
    const std::string m = meta.dump();
    const std::uint64_t len = m.size();
    put(&len, sizeof len);
    put(m.data(), m.size());
  }
  void block(const void* p, std::size_t bytes) {
    const std::uint64_t n = bytes;
    put(&n, sizeof n);
    put(p, bytes);
  }
  template <typename T>
  void vec(const std::vector<T>& v) {
    block(v.data(), v.size() * sizeof(T));
  }
  void field(const Field& f) { block(f.data(), f.size() * sizeof(float)); }
  void commit() {
    put(kEnd, sizeof kEnd);
    if (!ok_ || std::fflush(f_.get()) != 0)
      throw Error(path_.string() + ": cannot write the checkpoint (disk full?)");
    f_.reset();
    out_.commit();
  }

 private:
  void put(const void* p, std::size_t bytes) {
    if (ok_ && bytes && std::fwrite(p, 1, bytes, f_.get()) != bytes) ok_ = false;
  }
  fs::path path_;
  AtomicFile out_;
  File f_;
  bool ok_ = true;
};

class BlockReader {
 public:
  BlockReader(const fs::path& path, const char* magic) : f_(std::fopen(path.c_str(), "rb")) {
    char m[8];
    std::uint64_t len = 0;
    if (!f_ || !get(m, 8) || std::memcmp(m, magic, 8) != 0 || !get(&len, sizeof len) ||
        len > (std::uint64_t(1) << 30)) {
      ok_ = false;
      return;
    }
    std::string text(std::size_t(len), '\0');
    if (!get(text.data(), text.size())) return;
    try {
      meta = Json::parse(text);
    } catch (const Json::exception&) {
      ok_ = false;
    }
  }
  bool ok() const { return ok_; }
  // A block of exactly `bytes` bytes.
  bool block(void* p, std::size_t bytes) {
    std::uint64_t n = 0;
    if (!get(&n, sizeof n) || n != bytes) return ok_ = false;
    return get(p, bytes);
  }
  template <typename T>
  bool vec(std::vector<T>& v, std::size_t count) {
    v.resize(count);
    return block(v.data(), count * sizeof(T));
  }
  bool field(Field& f, int w, int h) {
    f = Field(w, h);
    return block(f.data(), f.size() * sizeof(float));
  }
  bool end() {
    char e[8];
    return get(e, 8) && std::memcmp(e, kEnd, 8) == 0;
  }
  Json meta;

 private:
  bool get(void* p, std::size_t bytes) {
    if (ok_ && bytes && std::fread(p, 1, bytes, f_.get()) != bytes) ok_ = false;
    return ok_;
  }
  File f_;
  bool ok_ = true;
};

int meta_int(const Json& j, const char* k) {
  return j.at(k).get<int>();
}

}  // namespace

void write_clip_checkpoint(const fs::path& path, const ClipCheckpoint& c) {
  Json meta = c.meta;
  meta["T"] = c.frames;
  meta["width"] = c.norm.width;
  meta["height"] = c.norm.height;
  meta["range"] = {c.norm.range.lo, c.norm.range.hi};
  meta["temporal_mean"] = !c.norm.temporal_mean.empty();
  BlockWriter w(path, kClipMagic, meta);
  w.vec(c.norm.frame_mean);
  w.vec(c.norm.temporal_mean);
  w.commit();
}

bool read_clip_checkpoint(const fs::path& path, ClipCheckpoint& c) {
  BlockReader r(path, kClipMagic);
  if (!r.ok()) return false;
  ClipCheckpoint out;
  try {
    out.frames = meta_int(r.meta, "T");
    out.norm.width = meta_int(r.meta, "width");
    out.norm.height = meta_int(r.meta, "height");
    out.norm.range = {r.meta.at("range").at(0).get<float>(), r.meta.at("range").at(1).get<float>()};
    const bool tm = r.meta.at("temporal_mean").get<bool>();
    if (out.frames < 2 || out.norm.width < 1 || out.norm.height < 1) return false;
    const std::size_t px = std::size_t(out.norm.width) * std::size_t(out.norm.height);
    if (!r.vec(out.norm.frame_mean, std::size_t(out.frames)) ||
        !r.vec(out.norm.temporal_mean, tm ? px : 0) || !r.end())
      return false;
    for (const char* k : {"frames", "stage_seconds"})
      if (!r.meta.contains(k)) return false;
  } catch (const Json::exception&) {
    return false;
  }
  out.meta = std::move(r.meta);
  c = std::move(out);
  return true;
}

void write_flow_checkpoint(const fs::path& path, const FlowCheckpoint& c) {
  Json meta = c.meta;
  meta["next"] = c.state.next;
  meta["levels"] = int(c.state.rebuilt.size());
  meta["failed_level"] = c.state.failed_level;
  meta["failed_what"] = c.state.failed_what;
  BlockWriter w(path, kFlowMagic, meta);
  for (const auto& e : c.state.ed) w.vec(e);
  for (const auto& it : c.state.iterations) w.vec(it);
  w.vec(c.speed);
  for (const Field& f : c.state.rebuilt) w.field(f);
  w.commit();
}

bool read_flow_checkpoint(const fs::path& path, const std::vector<std::pair<int, int>>& sizes,
                          int frames, FlowCheckpoint& c) {
  BlockReader r(path, kFlowMagic);
  if (!r.ok()) return false;
  FlowCheckpoint out;
  try {
    const int L = meta_int(r.meta, "levels");
    out.state.next = meta_int(r.meta, "next");
    out.state.failed_level = meta_int(r.meta, "failed_level");
    out.state.failed_what = r.meta.at("failed_what").get<std::string>();
    if (L != int(sizes.size()) || out.state.next < 0 || out.state.next > frames) return false;
    out.state.ed.resize(std::size_t(L));
    out.state.iterations.resize(std::size_t(L));
    out.state.rebuilt.resize(std::size_t(L));
    for (auto& e : out.state.ed)
      if (!r.vec(e, std::size_t(frames))) return false;
    for (auto& it : out.state.iterations)
      if (!r.vec(it, std::size_t(frames - 1))) return false;
    if (!r.vec(out.speed, std::size_t(frames))) return false;
    for (std::size_t i = 0; i < sizes.size(); ++i)
      if (!r.field(out.state.rebuilt[i], sizes[i].first, sizes[i].second)) return false;
    if (!r.end()) return false;
  } catch (const Json::exception&) {
    return false;
  }
  out.meta = std::move(r.meta);
  c = std::move(out);
  return true;
}

// Everything the patch depends on, for --resume (exact values, not the tidied ones of
// patch.json).
Json recon_resume_key(const ReconOptions& o) {
  const MassFlowParams& f = o.flow;
  Json k = Json::object();
  k["video"] = file_identity(o.video);
  k["frames"] = o.frames ? Json{o.frames->first, o.frames->last} : Json();
  k["roi"] = o.roi ? Json{o.roi->x, o.roi->y, o.roi->w, o.roi->h} : Json();
  if (o.rectify) {
    Json pts = Json::array();
    for (const Point2& p : o.rectify->quad) pts.push_back({p.x, p.y});
    k["rectify"] = {{"points", pts}, {"size", {o.rectify->width, o.rectify->height}}};
  } else {
    k["rectify"] = Json();
  }
  k["sigma"] = o.sigma;
  k["sfs"] = {o.sfs.iterations, o.sfs.sx, o.sfs.sy, o.sfs.sz};
  k["height_percentiles"] = {o.range_lo_percent, o.range_hi_percent};
  k["temporal_mean"] = o.temporal_mean;
  k["method"] = recon_method_name(o.method);
  k["flow"] = {f.alpha,     f.beta,       f.epsilon,   f.max_iterations, f.base_depth,
               f.min_depth, f.brightness, f.advection, int(f.solver),    int(f.discretisation)};
  k["foam_threshold"] = o.foam.threshold;
  k["foam_mask"] = o.foam_mask.empty() ? Json() : file_identity(o.foam_mask);
  k["compare"] = o.compare;
  k["write_inputs"] = o.write_inputs;
  k["frame_compression"] = exr_compression_name(o.frame_compression);
  k["program"] = program_identity();
  return k;
}

}  // namespace wc
