// watercast info PATCH [--check]: prints a patch's metadata; --check reads every frame.
// watercast info SCENE.json [--check]: one screen on a scene (docs/scenes.md "watercast info"):
// frames, fps and whether it loops, its surfaces, its sources (a recon source with its cache
// state: cached, not yet, stale), objects, set pieces, lights and sky, and the render settings.
// Nothing is reconstructed: with every recon source cached the scene is loaded (sizes, frames);
// otherwise what the file says is printed and the unknowns named. --check loads the scene
// whatever it costs (reconstructing what is not cached).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/verbs.h"
#include "author/render_settings.h"
#include "author/scene.h"
#include "author/scene_loops.h"
#include "author/source_recon.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/number_text.h"
#include "core/patch.h"

namespace wc::app {

namespace {

namespace fs = std::filesystem;

void info_patch(const std::string& dir, bool check) {
  PatchReader r(dir);
  const PatchInfo& i = r.info();
  double ed = 0;
  for (double e : i.ed_per_frame) ed += e;
  if (!i.ed_per_frame.empty()) ed /= double(i.ed_per_frame.size());
  std::printf("%s: %dx%d, %d frames at %g fps, method %s, mean ED %.4g, %.2f s\n", dir.c_str(),
              i.width, i.height, i.frames, i.fps, i.method.empty() ? "-" : i.method.c_str(), ed,
              i.seconds);
  if (check) {
    for (int t = 1; t <= i.frames; ++t) (void)r.frame(t);
    std::printf("all %d frames read and finite\n", i.frames);
  }
}

std::string vec_text(const Json& v) {
  if (!v.is_array()) return v.dump();
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + (v[i].is_number() ? number_text(v[i].get<double>()) : v[i].dump());
  return s + "]";
}

// One recon source found in the file: where, its plan and cache state.
struct ReconEntry {
  std::string where;
  ReconSourcePlan plan;
  ReconCacheState state;
};

// Every {"op": "recon"} object in the file (named or inline, at any depth).
void find_recon(const Json& j, const std::string& file, const std::string& path,
                const fs::path& dir, std::vector<ReconEntry>& out) {
  if (j.is_object()) {
    if (j.value("op", "") == "recon") {
      ReconSourcePlan p = plan_recon_source(JsonView(j, file, path), dir);
      const ReconCacheState s = recon_cache_state(p);
      out.push_back({path, std::move(p), s});
      return;
    }
    for (auto it = j.begin(); it != j.end(); ++it)
      find_recon(*it, file, path.empty() ? it.key() : path + "." + it.key(), dir, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      find_recon(j[i], file, path + "[" + std::to_string(i) + "]", dir, out);
  }
}

// A source definition in a few words: "blend of a, b, c (x, overlap [60, 60])".
std::string source_text(const Json& def) {
  if (def.is_string()) return "patch " + def.get<std::string>();
  if (!def.is_object()) return def.dump();
  const std::string op = def.value("op", "?");
  auto ref = [](const Json& r) { return r.is_string() ? r.get<std::string>() : "(inline)"; };
  std::string s = op;
  if (def.contains("input")) s += " of " + ref(def["input"]);
  if (def.contains("inputs") && def["inputs"].is_array()) {
    s += " of";
    for (std::size_t i = 0; i < def["inputs"].size(); ++i)
      s += (i ? ", " : " ") + ref(def["inputs"][i]);
  }
  if (def.contains("base"))
    s += " of " + ref(def["base"]) + " + " + ref(def.value("inner", Json()));
  std::string keys;
  for (auto it = def.begin(); it != def.end(); ++it) {
    const std::string k = it.key();
    if (k == "op" || k == "input" || k == "inputs" || k == "base" || k == "inner") continue;
    const std::string v = it->is_string() ? it->get<std::string>() : vec_text(*it);
    keys += (keys.empty() ? "" : ", ") + k + " " + v;
  }
  return keys.empty() ? s : s + " (" + keys + ")";
}

void info_scene(const fs::path& file, bool check) {
  const Json j = read_json_file(file);
  if (!j.is_object()) throw Error(file.string() + ": expected a scene (a JSON object)");
  fs::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  const Json sources = j.value("sources", Json::object());
  std::vector<ReconEntry> recon;
  find_recon(j, file.string(), "", dir, recon);
  int missing = 0;
  for (const ReconEntry& r : recon) missing += r.state != ReconCacheState::Cached;
  std::unique_ptr<Scene> sc;
  if (missing == 0 || check) sc = std::make_unique<Scene>(load_scene(file));
  if (check)  // the states after loading
    for (ReconEntry& r : recon) r.state = recon_cache_state(r.plan);

  std::printf("%s: %s\n", file.string().c_str(), j.value("name", file.stem().string()).c_str());
  const Json surfaces =
      j.contains("surfaces") ? j["surfaces"] : Json::array({j.value("surface", Json())});
  bool all_loop = true;
  for (const Json& s : surfaces)
    all_loop = all_loop && source_loops(s.value("source", Json()), sources);
  if (sc)
    std::printf("frames %d-%d (%d) at %s fps, %s s; %s\n", sc->frames.first, sc->frames.last,
                sc->frames.count(), number_text(sc->fps).c_str(),
                number_text(sc->frames.count() / sc->fps).c_str(),
                all_loop ? "loops (every surface's source ends in a loop)" : "does not loop");
  else
    std::printf("frames %s, fps: known once its %d recon source%s reconstructed; %s\n",
                j.contains("frames") ? j["frames"].get<std::string>().c_str() : "all", missing,
                missing == 1 ? " is" : "s are",
                all_loop ? "loops (every surface's source ends in a loop)" : "does not loop");
  std::printf("surfaces (%zu):\n", surfaces.size());
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const Json& s = surfaces[k];
    const Json base = s.value("base", Json::object());
    std::string line = "  " + s.value("name", std::string("surface")) + ": " +
                       base.value("type", std::string("rectangle")) + " base, source " +
                       (s.value("source", Json()).is_string() ? s["source"].get<std::string>()
                                                              : std::string("(inline)"));
    if (sc) {
      const SurfaceSettings& ss = sc->surface_at(k);
      line += ", " + std::to_string(ss.source->width()) + "x" +
              std::to_string(ss.source->height()) + " px, " + std::to_string(ss.source->frames()) +
              " frames";
    }
    line += ", subdivision " + std::to_string(s.value("subdivision", 1)) + ", height_scale " +
            number_text(s.value("height_scale", 0.05));
    if (s.contains("position")) line += ", at " + vec_text(s["position"]);
    if (s.contains("foam")) {
      const Json& f = s["foam"];
      line += ", foam";
      if (f.value("from_patch", false)) line += " from the patch";
      if (f.contains("layers")) line += " + " + std::to_string(f["layers"].size()) + " layer(s)";
    }
    std::printf("%s\n", line.c_str());
  }
  std::printf("sources (%zu named):\n", sources.size());
  for (auto it = sources.begin(); it != sources.end(); ++it) {
    std::string line = "  " + it.key() + ": " + source_text(*it);
    if (sc && sc->sources.count(it.key())) {
      const PatchSource& p = *sc->sources.at(it.key());
      line += " -> " + std::to_string(p.width()) + "x" + std::to_string(p.height()) + ", " +
              std::to_string(p.frames()) + " frames";
    }
    std::printf("%s\n", line.c_str());
  }
  if (!recon.empty()) {
    std::printf("recon cache (%zu source%s):\n", recon.size(), recon.size() == 1 ? "" : "s");
    for (const ReconEntry& r : recon)
      std::printf("  %s: %s, %s\n", r.where.c_str(), recon_cache_state_name(r.state),
                  r.plan.entry.string().c_str());
  }
  const Json objects = j.value("objects", Json::array());
  std::printf("objects (%zu):", objects.size());
  for (const Json& o : objects)
    std::printf(" %s %s%s;", o.value("type", std::string("?")).c_str(),
                o.value("name", std::string("")).c_str(),
                o.contains("surface") ? (" on " + o["surface"].get<std::string>()).c_str() : "");
  std::printf("\n");
  const Json set = j.value("set", Json::array());
  std::printf("set pieces (%zu):", set.size());
  for (const Json& p : set)
    std::printf(" %s%s;",
                p.contains("model") ? p["model"].get<std::string>().c_str()
                                    : p.value("type", std::string("?")).c_str(),
                p.contains("material") ? (" (" + p["material"].dump() + ")").c_str() : "");
  std::printf("\n");
  std::printf("lights:");
  if (!j.contains("lights")) std::printf(" one default sun");
  for (const Json& l : j.value("lights", Json::array())) {
    std::printf(" %s", l.value("type", std::string("sun")).c_str());
    if (l.contains("direction")) std::printf(" direction %s", vec_text(l["direction"]).c_str());
    if (l.contains("position")) std::printf(" at %s", vec_text(l["position"]).c_str());
    std::printf(" intensity %s;", number_text(l.value("intensity", 1.0)).c_str());
  }
  const Json env = j.value("environment", Json::object());
  if (env.contains("hdri"))
    std::printf("\nsky: hdri %s, strength %s, rotation %s deg\n",
                env["hdri"].get<std::string>().c_str(),
                number_text(env.value("hdri_strength", 1.0)).c_str(),
                number_text(env.value("hdri_rotation", 0.0)).c_str());
  else
    std::printf("\nsky: gradient (sky_zenith, sky_horizon)\n");
  const RenderSettings rs = read_render_settings(j.value("render", Json::object()), file.string());
  std::printf("render: %dx%d, %d spp, %s, %s view, exposure %s, shutter %s, max_depth %d\n",
              rs.width, rs.height, rs.spp, rs.style.c_str(), view_transform_name(rs.view_transform),
              number_text(rs.exposure).c_str(), number_text(rs.shutter).c_str(), rs.max_depth);
  if (j.contains("camera"))
    std::printf("camera: at %s looking at %s, fov %s deg\n",
                vec_text(j["camera"].value("position", Json())).c_str(),
                vec_text(j["camera"].value("look_at", Json())).c_str(),
                number_text(j["camera"].value("fov", 45.0)).c_str());
}

}  // namespace

void register_info(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "info", "Print a water patch's size, frames, method and metrics, or a scene's summary");
  static std::string path;
  static bool check = false;
  cmd->add_option("PATCH", path, "Patch folder, or a scene file (SCENE.json)")->required();
  cmd->add_flag("--check", check,
                "Patch: read every frame and check sizes, channels and values; scene: load it "
                "(reconstructing recon sources not yet cached)");
  cmd->callback([] {
    std::error_code ec;
    if (fs::is_regular_file(path, ec) || fs::path(path).extension() == ".json")
      info_scene(path, check);
    else
      info_patch(path, check);
  });
}

}  // namespace wc::app
