// The scene's set pieces (see set_pieces.h): each `set` entry with a `type` built by its
// kind's file (set_basin.cpp, set_terrain.cpp) round the footprints of the surfaces it names.
#include "author/set_pieces.h"

#include "author/scene.h"
#include "author/set_piece_kinds.h"
#include "core/json_io.h"

namespace wc {

namespace {

// The surface named by JSON string `v` ("" names the one surface of a one-surface scene).
const SurfaceSettings& named_surface(const Scene& scene, const JsonView& v) {
  const std::string name = v.string();
  std::string known;
  for (std::size_t k = 0; k < scene.surface_count(); ++k) {
    const SurfaceSettings& s = scene.surface_at(k);
    const std::string n = s.name.empty() ? "surface" : s.name;
    if (n == name) return s;
    known += (known.empty() ? "" : ", ") + n;
  }
  v.fail("no surface '" + name + "' (the scene's surfaces: " + known + ")");
}

Footprint footprint(const Scene& scene, const JsonView& v) {
  const SurfaceSettings& s = named_surface(scene, v);
  return surface_footprint(s, scene.file.string() + ": " + s.field + ".base");
}

}  // namespace

bool has_set_pieces(const Scene& scene) {
  if (!scene.set.is_array()) return false;
  for (const Json& e : scene.set)
    if (e.is_object() && e.contains("type")) return true;
  return false;
}

std::vector<SetPieceMesh> make_set_pieces(const Scene& scene) {
  std::vector<SetPieceMesh> out;
  if (!has_set_pieces(scene)) return out;
  const JsonView set(scene.set, scene.file.string(), "set");
  int basins = 0, terrains = 0, troughs = 0, pillars = 0, rocks = 0;
  for (std::size_t k = 0; k < set.size(); ++k) {
    const JsonView v = set.at(k);
    if (!v.has("type")) continue;  // an OBJ model (author/scene_set.h)
    if (v.has("model")) v.at("model").fail("a set piece with a type has no model");
    const std::string type = v.at("type").string();
    // A one-surface scene's surface is "surface" and need not be named.
    const bool one = scene.surface_count() == 1;
    if (type == "basin") {
      if (!v.has("surface") && !one) v.fail("missing key 'surface'");
      const Footprint fp =
          v.has("surface")
              ? footprint(scene, v.at("surface"))
              : surface_footprint(scene.surface, scene.file.string() + ": surface.base");
      out.push_back(make_set_basin(v, fp, "basin" + std::to_string(++basins)));
    } else if (type == "terrain") {
      // Surfaces by name, or {"name": NAME, "inset": d} to move that one's bank top.
      const double inset = v.has("inset") ? v.at("inset").number(-1e6, 1e6) : 0.05;
      std::vector<Footprint> fps;
      std::vector<double> insets;
      auto add = [&](const JsonView& e) {
        if (e.raw().is_object()) {
          e.allow_keys({"name", "inset"});
          fps.push_back(footprint(scene, e.at("name")));
          insets.push_back(e.has("inset") ? e.at("inset").number(-1e6, 1e6) : inset);
        } else {
          fps.push_back(footprint(scene, e));
          insets.push_back(inset);
        }
      };
      if (v.has("surface") && v.has("surfaces")) v.at("surfaces").fail("give surface or surfaces");
      if (v.has("surfaces")) {
        const JsonView l = v.at("surfaces");
        if (l.size() == 0) l.fail("expected at least one surface");
        for (std::size_t i = 0; i < l.size(); ++i) add(l.at(i));
      } else if (v.has("surface")) {
        add(v.at("surface"));
      } else {
        if (!one) v.fail("missing key 'surface'");
        fps.push_back(surface_footprint(scene.surface, scene.file.string() + ": surface.base"));
        insets.push_back(inset);
      }
      out.push_back(make_set_terrain(v, fps, insets, "terrain" + std::to_string(++terrains)));
    } else if (type == "trough") {
      if (!v.has("surface") && !one) v.fail("missing key 'surface'");
      const Footprint fp =
          v.has("surface")
              ? footprint(scene, v.at("surface"))
              : surface_footprint(scene.surface, scene.file.string() + ": surface.base");
      out.push_back(make_set_trough(v, fp, "trough" + std::to_string(++troughs)));
    } else if (type == "pillar") {
      const std::string pname = "pillar" + std::to_string(++pillars);
      if (v.has("surface")) {
        const Footprint fp = footprint(scene, v.at("surface"));
        out.push_back(make_set_pillar(v, &fp, pname));
      } else {
        out.push_back(make_set_pillar(v, nullptr, pname));
      }
    } else if (type == "rocks") {
      // Along the surface's edge, or round a circle / at positions with its rest level (a
      // one-surface scene's, unless `z` is given) as their waterline.
      const std::string rname = "rocks" + std::to_string(++rocks);
      if (v.has("surface") || (one && !v.has("z"))) {
        const Footprint fp =
            v.has("surface")
                ? footprint(scene, v.at("surface"))
                : surface_footprint(scene.surface, scene.file.string() + ": surface.base");
        out.push_back(make_set_rocks(v, &fp, rname));
      } else {
        out.push_back(make_set_rocks(v, nullptr, rname));
      }
    } else {
      v.at("type").fail("unknown set piece '" + type +
                        "' (known: basin, terrain, trough, pillar, rocks)");
    }
  }
  return out;
}

}  // namespace wc
