// The `recon` source and its cache (see source_recon.h; docs/scenes.md "Sources").
#include "author/source_recon.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/exr_io.h"
#include "core/frame_range.h"
#include "core/number_text.h"
#include "core/progress.h"
#include "core/resume_dir.h"
#include "recon/preprocess.h"
#include "recon/rectify.h"
#include "recon/velocity_clip.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

std::atomic<int> n_loaded{0}, n_reconstructed{0};

// Every key of `watercast recon` (its flags, --no-inputs as no_inputs), the video and the folder.
#define WC_RECON_KEYS                                                                           \
  "op", "video", "roi", "frames", "method", "foam_threshold", "foam_mask", "rectify",           \
      "rectify_size", "sigma", "sfs_iterations", "light", "temporal_mean", "alpha", "beta",     \
      "epsilon", "max_iterations", "base_depth", "min_depth", "solver", "compare", "no_inputs", \
      "frame_compression", "cache"

// A key's value as the flag's text: a string as it is, a number, or numbers joined by commas
// (roi [x, y, w, h] -> "x,y,w,h"), so the flag parsers check it.
std::string flag_text(const JsonView& v) {
  const Json& j = v.raw();
  if (j.is_string()) return j.get<std::string>();
  if (j.is_number()) return number_text(v.number());
  if (j.is_array()) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) s += ',';
      s += number_text(v.at(i).number());
    }
    return s;
  }
  v.fail("expected a number, a list of numbers or a string");
}

// A UsageError of the recon parsers or checks, "--sigma: 60 is not in 0..50", re-thrown at the
// field it names ("sources.river.sigma: 60 is not in 0..50"); flags in the text read as keys.
[[noreturn]] void refail(const JsonView& def, const std::string& message) {
  std::string m = message;
  for (std::size_t p = m.find("--"); p != std::string::npos; p = m.find("--", p)) {
    m.erase(p, 2);
    for (std::size_t q = p; q < m.size() && (std::isalnum((unsigned char)m[q]) || m[q] == '-'); ++q)
      if (m[q] == '-') m[q] = '_';
  }
  std::size_t end = 0;
  while (end < m.size() && (std::isalnum((unsigned char)m[end]) || m[end] == '_')) ++end;
  const std::string field = m.substr(0, end);
  if (end > 0 && end < m.size() && (m[end] == ':' || m[end] == ' ') && def.has(field)) {
    std::string rest = m.substr(end + 1);
    if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
    def.at(field).fail(rest);
  }
  def.fail(m);
}

ReconOptions parse_options(const JsonView& def, const fs::path& scene_dir) {
  def.allow_keys({WC_RECON_KEYS});
  ReconOptions o;
  o.video = scene_dir / def.at("video").string();
  std::error_code ec;
  if (!fs::is_regular_file(o.video, ec)) def.at("video").fail("no such video " + o.video.string());
  try {
    if (def.has("frames")) o.frames = parse_frame_range(flag_text(def.at("frames")), "--frames");
    if (def.has("roi")) o.roi = parse_roi(flag_text(def.at("roi")), "--roi");
    if (def.has("rectify") != def.has("rectify_size"))
      (def.has("rectify") ? def.at("rectify") : def.at("rectify_size"))
          .fail("rectify and rectify_size go together (the quad and the W,H of its grid)");
    if (def.has("rectify")) {
      Rectification r;
      r.quad = parse_rectify_points(flag_text(def.at("rectify")), "--rectify");
      parse_rectify_size(flag_text(def.at("rectify_size")), r.width, r.height, "--rectify-size");
      o.rectify = r;
    }
    if (def.has("method")) o.method = parse_recon_method(def.at("method").string());
    if (def.has("foam_threshold")) o.foam.threshold = float(def.at("foam_threshold").number());
    if (def.has("foam_mask")) {
      o.foam_mask = scene_dir / def.at("foam_mask").string();
      if (!fs::is_regular_file(o.foam_mask, ec))
        def.at("foam_mask").fail("no such image " + o.foam_mask.string());
    }
    if (def.has("sigma")) o.sigma = float(def.at("sigma").number());
    if (def.has("sfs_iterations")) o.sfs.iterations = def.at("sfs_iterations").integer();
    if (def.has("light")) {
      const JsonView l = def.at("light");
      if (l.size() != 3) l.fail("expected [Sx, Sy, Sz]");
      o.sfs.sx = float(l.at(std::size_t(0)).number());
      o.sfs.sy = float(l.at(std::size_t(1)).number());
      o.sfs.sz = float(l.at(std::size_t(2)).number());
      if (o.sfs.sz == 0) l.fail("Sz must not be 0 (ps = Sx/Sz, qs = Sy/Sz)");
    }
    if (def.has("temporal_mean")) {
      const JsonView t = def.at("temporal_mean");
      if (t.raw().is_boolean()) {
        o.temporal_mean = t.boolean();
      } else {
        const std::string s = t.string();
        if (s != "on" && s != "off") t.fail("'" + s + "' is not on or off");
        o.temporal_mean = s == "on";
      }
    }
    MassFlowParams& p = o.flow;
    if (def.has("alpha")) p.alpha = float(def.at("alpha").number());
    if (def.has("beta")) p.beta = float(def.at("beta").number());
    if (def.has("epsilon")) p.epsilon = float(def.at("epsilon").number());
    if (def.has("max_iterations")) p.max_iterations = def.at("max_iterations").integer();
    if (def.has("base_depth")) p.base_depth = float(def.at("base_depth").number());
    if (def.has("min_depth")) {
      p.min_depth = float(def.at("min_depth").number());
      if (!(p.min_depth > 0)) def.at("min_depth").fail("must be positive");
    }
    if (def.has("solver")) {
      const std::string s = def.at("solver").string();
      if (s != "fast" && s != "jacobi") def.at("solver").fail("'" + s + "' is not fast or jacobi");
      p.solver = s == "jacobi" ? FlowSolverKind::Jacobi : FlowSolverKind::Fast;
    }
    o.compare = def.boolean_or("compare", false);
    o.write_inputs = !def.boolean_or("no_inputs", false);
    if (def.has("frame_compression"))
      o.frame_compression =
          parse_exr_compression(def.at("frame_compression").string(), "--frame-compression");
  } catch (const UsageError& e) {
    refail(def, e.what());
  }
  return o;
}

// The video's bytes hashed once per process per file identity (path, size, mtime).
std::string video_hash(const fs::path& video) {
  static std::mutex m;
  static std::map<std::string, std::string> memo;
  const std::string id = file_identity(video).dump();
  std::lock_guard lock(m);
  auto it = memo.find(id);
  if (it == memo.end()) it = memo.emplace(id, file_hash(video)).first;
  return it->second;
}

// The definition as it names the source (the folder it is cached in left out).
Json definition_of(const Json& def) {
  Json d = def;
  d.erase("cache");
  return d;
}

fs::path cache_dir_for(const JsonView& def, const fs::path& scene_dir) {
  if (def.has("cache")) {
    const std::string c = def.at("cache").string();
    if (c.empty()) def.at("cache").fail("expected a folder");
    return fs::absolute(scene_dir / c).lexically_normal();
  }
  return default_recon_cache_dir();
}

std::string key_of(const Json& def, const ReconOptions& o) {
  Json k = definition_of(def);
  k.erase("video");
  k["video_content"] = video_hash(o.video);
  if (!o.foam_mask.empty()) k["foam_mask"] = file_hash(o.foam_mask);
  k["program"] = program_identity();
  return text_hash(k.dump());
}

fs::path sidecar_of(const fs::path& entry) {
  fs::path s = entry;
  s.replace_extension(".source.json");
  return s;
}

bool complete(const fs::path& entry) {
  std::error_code ec;
  return fs::is_regular_file(entry / "patch.json", ec);
}

// The entries of the same source (identity) but another key, by their sidecars.
std::vector<fs::path> stale_entries(const ReconSourcePlan& p) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(p.cache_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    const std::string suffix = ".source.json";
    if (n.size() <= suffix.size() || n.compare(n.size() - suffix.size(), suffix.size(), suffix))
      continue;
    try {
      const Json s = read_json_file(it->path());
      if (s.value("identity", Json()) != p.identity || s.value("key", "") == p.key) continue;
      fs::path e = it->path();
      e.replace_extension("");  // .source
      e.replace_extension(".patch");
      if (complete(e)) out.push_back(e);
    } catch (const Error&) {
      // an unreadable sidecar (a foreign file): not ours to judge
    }
  }
  return out;
}

void write_sidecar(const ReconSourcePlan& p) {
  AtomicFile f(sidecar_of(p.entry));
  {
    std::ofstream o(f.temp());
    o << Json{{"key", p.key}, {"identity", p.identity}}.dump(2) << "\n";
    if (!o.flush()) throw Error(sidecar_of(p.entry).string() + ": cannot write");
  }
  f.commit();
}

// An exclusive flock on `.<entry>.lock` in the cache folder, held while alive.
class EntryLock {
 public:
  explicit EntryLock(const fs::path& entry) {
    std::string name = ".";
    name += entry.filename().string();
    name += ".lock";
    const fs::path lock = entry.parent_path() / name;
    fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw Error(lock.string() + ": cannot open the recon cache's lock (" + std::strerror(errno) +
                  ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
    if (errno != EWOULDBLOCK) return;  // a file system without locks: used unlocked
    if (!Progress::quiet())
      std::fprintf(stderr, "watercast: recon cache: waiting for another process making %s\n",
                   entry.string().c_str());
    while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~EntryLock() { ::close(fd_); }
  EntryLock(const EntryLock&) = delete;
  EntryLock& operator=(const EntryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

fs::path default_recon_cache_dir() {
  if (const char* d = std::getenv("WATERCAST_RECON_CACHE"); d && *d)
    return fs::absolute(d).lexically_normal();
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return fs::absolute(fs::path(x) / "watercast" / "recon").lexically_normal();
  if (const char* h = std::getenv("HOME"); h && *h)
    return fs::absolute(fs::path(h) / ".cache" / "watercast" / "recon").lexically_normal();
  throw Error(
      "recon cache: no folder (set WATERCAST_RECON_CACHE, XDG_CACHE_HOME or HOME, or give the "
      "source a \"cache\" key)");
}

ReconSourcePlan plan_recon_source(const JsonView& def, const fs::path& scene_dir) {
  ReconSourcePlan p;
  p.options = parse_options(def, scene_dir);
  p.cache_dir = cache_dir_for(def, scene_dir);
  p.key = key_of(def.raw(), p.options);
  p.entry = p.cache_dir / (p.options.video.stem().string() + "-" + p.key + ".patch");
  p.options.output = p.entry;
  p.identity = {{"video", fs::absolute(p.options.video).lexically_normal().string()},
                {"definition", definition_of(def.raw())}};
  try {
    check_recon_options(p.options);
  } catch (const UsageError& e) {
    refail(def, e.what());
  }
  return p;
}

ReconCacheState recon_cache_state(const ReconSourcePlan& plan) {
  if (complete(plan.entry)) return ReconCacheState::Cached;
  return stale_entries(plan).empty() ? ReconCacheState::NotYet : ReconCacheState::Stale;
}

const char* recon_cache_state_name(ReconCacheState s) {
  switch (s) {
    case ReconCacheState::Cached:
      return "cached";
    case ReconCacheState::NotYet:
      return "not yet";
    case ReconCacheState::Stale:
      return "stale";
  }
  return "?";
}

namespace {

// Reconstructs the entry under its lock unless another process made it meanwhile; true when
// this process reconstructed it.
bool make_entry(const JsonView& def, const ReconSourcePlan& plan) {
  EntryLock lock(plan.entry);
  if (complete(plan.entry)) return false;  // made while we waited for the lock
  const auto t0 = std::chrono::steady_clock::now();
  run_recon(plan.options);
  write_sidecar(plan);
  std::error_code ec;
  for (const fs::path& old : stale_entries(plan)) {  // out of date: never read again
    fs::remove_all(old, ec);
    fs::remove(sidecar_of(old), ec);
  }
  if (!Progress::quiet())
    std::fprintf(stderr, "watercast: recon: %s: reconstructed %s into %s (%.1f s)\n",
                 def.path().c_str(), plan.options.video.filename().c_str(), plan.entry.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return true;
}

}  // namespace

PatchSourcePtr open_recon_source(const JsonView& def, const ReconSourcePlan& plan) {
  std::error_code ec;
  bool created = false;
  try {
    if (!complete(plan.entry)) {
      created = !fs::exists(plan.cache_dir, ec);
      fs::create_directories(plan.cache_dir, ec);
      if (ec)
        def.fail(plan.cache_dir.string() + ": cannot create the recon cache (" + ec.message() +
                 ")");
      if (make_entry(def, plan)) {
        ++n_reconstructed;
        return std::make_shared<DiskPatchSource>(plan.entry);
      }
    }
    ++n_loaded;
    return std::make_shared<DiskPatchSource>(plan.entry);
  } catch (const Error& e) {
    if (created) {  // a folder this run made holds nothing but its lock: removed again
      std::size_t n = 0;
      for (fs::directory_iterator it(plan.cache_dir, ec), end; !ec && it != end; it.increment(ec))
        ++n;
      if (!ec && n <= 1) fs::remove_all(plan.cache_dir, ec);
    }
    const std::string m = e.what(), prefix = def.file() + ": ";
    if (m.rfind(prefix, 0) == 0) throw;
    refail(def, m);
  }
}

std::string recon_source_key(const Json& def, const fs::path& scene_dir) {
  const JsonView v(def, "shot cache");
  return plan_recon_source(v, scene_dir).key;
}

ReconCacheCounts recon_cache_counts() {
  return {n_loaded.load(), n_reconstructed.load()};
}

}  // namespace wc
