// The per-shot cache (see shot_cache.h; docs/farm.md).
#include "author/shot_cache.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <system_error>
#include <vector>

#include "author/source_recon.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/exr_io.h"
#include "core/resume_dir.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

std::mutex dir_mutex;
bool dir_overridden = false;
std::optional<fs::path> dir_override;
std::atomic<int> n_loaded{0}, n_computed{0};

constexpr const char* kChannelNames[kPatchChannels] = {"height", "sfs", "u", "v", "foam"};

// One line on stderr per entry, in processes given the folder by the environment (a farm
// task's log says what it loaded); a process that set the folder itself reports on its own.
void note(const char* what, const fs::path& file) {
  {
    std::lock_guard lock(dir_mutex);
    if (dir_overridden) return;
  }
  std::fprintf(stderr, "watercast: shot cache: %s %s\n", what, file.string().c_str());
}

// Every file of a patch folder (not hidden ones: temporaries), by identity, in name order.
Json patch_identity(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (!n.empty() && n[0] == '.') {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file(ec)) files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  Json ids = Json::array();
  for (const fs::path& f : files) ids.push_back(file_identity(f));
  return {{"patch", fs::absolute(folder).lexically_normal().string()}, {"files", ids}};
}

// The definition with every named source resolved and every patch folder identified; the
// keys that hold a source reference are those of author/scene_sources.cpp.
Json resolve(const Json& def, const Json* sources, const fs::path& dir, int depth);

Json resolve_ref(const Json& ref, const Json* sources, const fs::path& dir, int depth) {
  if (ref.is_string() && sources && sources->contains(ref.get<std::string>()))
    return resolve(sources->at(ref.get<std::string>()), sources, dir, depth + 1);
  return resolve(ref, sources, dir, depth + 1);
}

Json resolve(const Json& def, const Json* sources, const fs::path& dir, int depth) {
  if (depth > 256) throw Error("shot cache: sources nested too deeply (a cycle?)");
  if (def.is_string()) return patch_identity(dir / def.get<std::string>());
  if (!def.is_object()) return def;
  if (def.value("op", "") == "patch" && def.contains("path") && def.at("path").is_string())
    return patch_identity(dir / def.at("path").get<std::string>());
  if (def.value("op", "") == "recon")  // the video's content, the options, the program
    return {{"recon", recon_source_key(def, dir)}};
  Json out = def;
  for (const char* k : {"input", "base", "inner"})
    if (def.contains(k)) out[k] = resolve_ref(def.at(k), sources, dir, depth);
  if (def.contains("inputs") && def.at("inputs").is_array()) {
    Json in = Json::array();
    for (const Json& r : def.at("inputs")) in.push_back(resolve_ref(r, sources, dir, depth));
    out["inputs"] = in;
  }
  return out;
}

std::optional<BlendWeights> load_weights(const fs::path& file, int w, int h) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  try {
    ExrReadOptions opt;
    opt.check_size = [&](int fw, int fh) {
      if (fw != w || fh != h) throw Error(file.string() + ": not the expected size");
    };
    ExrImage img = read_exr(file, opt);
    BlendWeights bw;
    bw.width = w;
    bw.height = h;
    for (int c = 0; c < kPatchChannels; ++c) {
      const std::string n = kChannelNames[c];
      for (auto [prefix, field] :
           {std::pair{"wa.", &bw.wa[c]}, {"wb.", &bw.wb[c]}, {"c.", &bw.c[c]}}) {
        auto it = img.channels.find(prefix + n);
        if (it == img.channels.end() || img.types.at(prefix + n) != ChannelType::Float)
          return std::nullopt;
        *field = std::move(it->second);
      }
    }
    return bw;
  } catch (const Error&) {
    return std::nullopt;  // unreadable or foreign: recomputed and replaced
  }
}

void store_weights(const fs::path& file, const BlendWeights& bw) {
  std::vector<ExrChannelOut> ch;
  for (int c = 0; c < kPatchChannels; ++c) {
    const std::string n = kChannelNames[c];
    ch.push_back({"wa." + n, &bw.wa[c]});
    ch.push_back({"wb." + n, &bw.wb[c]});
    ch.push_back({"c." + n, &bw.c[c]});
  }
  AtomicFile f(file);
  write_exr(f.temp(), ch, ExrCompression::Zip);
  f.commit();
}

std::optional<LoopChoice> load_choice(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  try {
    const Json j = read_json_file(file);
    LoopChoice c;
    c.start = j.at("start").get<int>();
    c.length = j.at("length").get<int>();
    c.overlap = j.at("overlap").get<int>();
    c.cost = j.at("cost").get<double>();
    c.distance = j.at("distance").get<double>();
    c.automatic = j.at("automatic").get<bool>();
    return c;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// The cache folder, created; nullopt when none is set or it cannot be made (then nothing is
// cached: the cache only saves time, it never decides a result).
std::optional<fs::path> usable_dir() {
  const std::optional<fs::path> d = shot_cache_dir();
  if (!d) return std::nullopt;
  std::error_code ec;
  fs::create_directories(*d, ec);
  if (!fs::is_directory(*d, ec)) {
    note("cannot use the folder (computing in this process)", *d);
    return std::nullopt;
  }
  return d;
}

}  // namespace

void set_shot_cache_dir(std::optional<fs::path> dir) {
  std::lock_guard lock(dir_mutex);
  dir_overridden = true;
  dir_override = dir && !dir->empty() ? dir : std::nullopt;
}

std::optional<fs::path> shot_cache_dir() {
  {
    std::lock_guard lock(dir_mutex);
    if (dir_overridden) return dir_override;
  }
  const char* env = std::getenv("WATERCAST_SHOT_CACHE");
  if (!env || !*env) return std::nullopt;
  return fs::path(env);
}

std::string shot_cache_key(const Json& def, const Json* sources, const fs::path& dir) {
  if (!shot_cache_dir()) return "";
  const Json k = {{"definition", resolve(def, sources, dir, 0)}, {"program", program_identity()}};
  return text_hash(k.dump());
}

BlendWeights cached_blend_weights(const std::string& key, int width, int height,
                                  const std::function<BlendWeights()>& compute) {
  const std::optional<fs::path> dir = key.empty() ? std::nullopt : usable_dir();
  if (!dir) return compute();
  const fs::path file = *dir / ("blend-" + key + ".exr");
  if (std::optional<BlendWeights> w = load_weights(file, width, height)) {
    ++n_loaded;
    note("loaded", file);
    return std::move(*w);
  }
  BlendWeights w = compute();
  ++n_computed;
  try {
    store_weights(file, w);
    note("computed", file);
  } catch (const Error&) {
    note("computed (cannot write)", file);
  }
  return w;
}

LoopChoice cached_loop_choice(const std::string& key, const std::function<LoopChoice()>& compute) {
  const std::optional<fs::path> dir = key.empty() ? std::nullopt : usable_dir();
  if (!dir) return compute();
  const fs::path file = *dir / ("loop-" + key + ".json");
  if (std::optional<LoopChoice> c = load_choice(file)) {
    ++n_loaded;
    note("loaded", file);
    return *c;
  }
  const LoopChoice c = compute();
  ++n_computed;
  try {
    write_json_file(file, {{"start", c.start},
                           {"length", c.length},
                           {"overlap", c.overlap},
                           {"cost", c.cost},
                           {"distance", c.distance},
                           {"automatic", c.automatic}});
    note("computed", file);
  } catch (const Error&) {
    note("computed (cannot write)", file);
  }
  return c;
}

ShotCacheCounts shot_cache_counts() {
  return {n_loaded.load(), n_computed.load()};
}

}  // namespace wc
