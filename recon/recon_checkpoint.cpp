// Layout (little-endian, as the machine writes it): "WCRECON1", int32 width, height, frames,
// uint64 length of the meta JSON, the JSON text, frames doubles (ED), then per frame the
// sfs, height, u, v floats (width·height each) and the input bytes, then "WCEND\n\n\n".
#include "recon/recon_checkpoint.h"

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

constexpr char kMagic[8] = {'W', 'C', 'R', 'E', 'C', 'O', 'N', '1'};
constexpr char kEnd[8] = {'W', 'C', 'E', 'N', 'D', '\n', '\n', '\n'};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

void write_recon_checkpoint(const fs::path& path, const ReconCheckpoint& c) {
  const int n = c.frames();
  const std::size_t px = std::size_t(c.width) * std::size_t(c.height);
  if (c.rebuilt.size() != std::size_t(n) || c.u.size() != std::size_t(n) ||
      c.v.size() != std::size_t(n) || c.input.size() != std::size_t(n) ||
      c.ed.size() != std::size_t(n))
    throw Error("internal: recon checkpoint with inconsistent frame counts");
  AtomicFile out(path);
  {
    File f(std::fopen(out.temp().c_str(), "wb"));
    if (!f) throw Error(path.string() + ": cannot write the checkpoint");
    bool ok = true;
    const auto put = [&](const void* p, std::size_t bytes) {
      if (ok && bytes && std::fwrite(p, 1, bytes, f.get()) != bytes) ok = false;
    };
    const std::int32_t dims[3] = {c.width, c.height, n};
    const std::string meta = c.meta.dump();
    const std::uint64_t len = meta.size();
    put(kMagic, sizeof kMagic);
    put(dims, sizeof dims);
    put(&len, sizeof len);
    put(meta.data(), meta.size());
    put(c.ed.data(), c.ed.size() * sizeof(double));
    for (int t = 0; t < n; ++t) {
      const std::size_t k = std::size_t(t);
      for (const Field* fl : {&c.sfs[k], &c.rebuilt[k], &c.u[k], &c.v[k]}) {
        if (fl->size() != px) throw Error("internal: recon checkpoint frame of the wrong size");
        put(fl->data(), px * sizeof(float));
      }
      if (c.input[k].size() != px) throw Error("internal: recon checkpoint input of wrong size");
      put(c.input[k].data(), px);
    }
    put(kEnd, sizeof kEnd);
    if (!ok || std::fflush(f.get()) != 0)
      throw Error(path.string() + ": cannot write the checkpoint (disk full?)");
  }
  out.commit();
}

bool read_recon_checkpoint(const fs::path& path, ReconCheckpoint& c) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) return false;
  bool ok = true;
  const auto get = [&](void* p, std::size_t bytes) {
    if (ok && bytes && std::fread(p, 1, bytes, f.get()) != bytes) ok = false;
    return ok;
  };
  char magic[8];
  std::int32_t dims[3];
  std::uint64_t len = 0;
  if (!get(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0) return false;
  if (!get(dims, sizeof dims) || !get(&len, sizeof len)) return false;
  const int w = dims[0], h = dims[1], n = dims[2];
  if (w < 1 || h < 1 || n < 1 || w > (1 << 15) || h > (1 << 15) || n > (1 << 20) ||
      len > (std::uint64_t(1) << 30))
    return false;
  std::string meta(std::size_t(len), '\0');
  if (!get(meta.data(), meta.size())) return false;
  ReconCheckpoint r;
  try {
    r.meta = Json::parse(meta);
  } catch (const Json::exception&) {
    return false;
  }
  r.width = w;
  r.height = h;
  r.ed.resize(std::size_t(n));
  if (!get(r.ed.data(), r.ed.size() * sizeof(double))) return false;
  const std::size_t px = std::size_t(w) * std::size_t(h);
  for (int t = 0; t < n && ok; ++t) {
    for (std::vector<Field>* dst : {&r.sfs, &r.rebuilt, &r.u, &r.v}) {
      Field fl(w, h);
      get(fl.data(), px * sizeof(float));
      dst->push_back(std::move(fl));
    }
    std::vector<std::uint8_t> in(px);
    get(in.data(), px);
    r.input.push_back(std::move(in));
  }
  char end[8];
  if (!get(end, sizeof end) || std::memcmp(end, kEnd, sizeof end) != 0) return false;
  c = std::move(r);
  return true;
}

bool restore_recon_timings(const Json& meta, ReconTimings& t) {
  try {
    const Json& j = meta.at("stage_seconds");
    t.decode = j.at("decode").get<double>();
    t.sfs = j.at("sfs").get<double>();
    t.normalise = j.at("normalise").get<double>();
    t.velocity = j.at("velocity").get<double>();
    t.compare = j.at("compare").get<double>();
    t.total = j.at("total").get<double>();
    for (const char* k : {"frames", "raw_depth_range", "velocity", "ed_per_frame_by_method"})
      if (!meta.contains(k)) return false;
    return true;
  } catch (const Json::exception&) {
    return false;
  }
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
