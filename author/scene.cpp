// Scene files (docs/scenes.md): the top level, the surface (thesis Section 4.6 shaping, Section
// 4.5 foam layers), objects (Section 4.4), and the settings render and export read.
#include "author/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <system_error>

#include "author/foam_layer.h"
#include "author/operations.h"
#include "author/scene_file_path.h"
#include "author/scene_loops.h"
#include "author/scene_values.h"
#include "author/source_parse.h"
#include "author/subdivide.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/limits.h"
#include "core/number_text.h"
#include "core/paths.h"

namespace wc {

namespace fs = std::filesystem;

namespace scene_json {

Vec3d vec3(const JsonView& v) {
  if (v.size() != 3) v.fail("expected [x, y, z]");
  return {v.at(std::size_t(0)).number(), v.at(std::size_t(1)).number(),
          v.at(std::size_t(2)).number()};
}

Vec3d color(const JsonView& v) {
  if (v.size() != 3) v.fail("expected [r, g, b]");
  return {v.at(std::size_t(0)).number(0, 1e6), v.at(std::size_t(1)).number(0, 1e6),
          v.at(std::size_t(2)).number(0, 1e6)};
}

}  // namespace scene_json

namespace {

using scene_json::color;
using scene_json::vec3;

// [w, h] of positive integers.
void size2(const JsonView& v, int& w, int& h) {
  if (v.size() != 2) v.fail("expected [width, height]");
  w = v.at(std::size_t(0)).integer(1, 1 << 15);
  h = v.at(std::size_t(1)).integer(1, 1 << 15);
}

std::vector<std::array<double, 2>> profile(const JsonView& v) {
  std::vector<std::array<double, 2>> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2d p = json_vec2(v.at(k));
    if (p.x < 0 || p.x > 1) v.at(k).fail("the radius fraction must lie in [0, 1]");
    if (k > 0 && !(p.x > out.back()[0])) v.at(k).fail("radius fractions must increase");
    out.push_back({p.x, p.y});
  }
  return out;
}

BaseSpec parse_base(const JsonView& b, int W, int H) {
  BaseSpec s;
  const std::string type = b.at("type").string();
  if (type == "rectangle") {
    b.allow_keys({"type", "size", "pixel_size"});
    s.kind = BaseKind::Rectangle;
    if (b.has("size") && b.has("pixel_size"))
      b.at("pixel_size").fail("give size or pixel_size, not both");
    if (b.has("size")) {
      const Vec2d sz = json_vec2(b.at("size"));
      if (!(sz.x > 0 && sz.y > 0)) b.at("size").fail("expected two positive numbers");
      s.size_x = sz.x, s.size_y = sz.y;
    } else {
      const double px = b.has("pixel_size") ? b.at("pixel_size").number(1e-9, 1e9) : 0.01;
      s.size_x = px * (W - 1), s.size_y = px * (H - 1);
    }
  } else if (type == "strip") {
    b.allow_keys({"type", "path", "curve", "width"});
    s.kind = BaseKind::Strip;
    const JsonView p = b.at("path");
    if (p.size() < 2) p.fail("expected at least two points");
    for (std::size_t k = 0; k < p.size(); ++k) {
      const JsonView q = p.at(k);
      if (q.size() == 2) {
        const Vec2d v = json_vec2(q);
        s.path.push_back({v.x, v.y, 0});
      } else if (q.size() == 3) {
        s.path.push_back(vec3(q));
      } else {
        q.fail("expected [x, y] or [x, y, z]");
      }
    }
    const std::string curve = b.string_or("curve", "catmull-rom");
    if (curve != "catmull-rom" && curve != "polyline")
      b.at("curve").fail("expected \"catmull-rom\" or \"polyline\"");
    s.curve = curve == "polyline" ? CurveKind::Polyline : CurveKind::CatmullRom;
    if (b.has("width")) {
      s.width = b.at("width").number(1e-9, 1e9);
    } else {  // keep the patch's aspect ratio
      double L = 0;
      for (std::size_t k = 1; k < s.path.size(); ++k) L += length(s.path[k] - s.path[k - 1]);
      s.width = L * (H - 1) / (W - 1);
    }
  } else if (type == "disc") {
    b.allow_keys({"type", "radius", "profile"});
    s.kind = BaseKind::Disc;
    s.outer_radius = b.at("radius").number(1e-9, 1e9);
    if (b.has("profile")) s.profile = profile(b.at("profile"));
  } else if (type == "ring") {
    b.allow_keys({"type", "inner_radius", "outer_radius", "profile"});
    s.kind = BaseKind::Ring;
    s.inner_radius = b.at("inner_radius").number(1e-9, 1e9);
    s.outer_radius = b.at("outer_radius").number(1e-9, 1e9);
    if (!(s.outer_radius > s.inner_radius))
      b.at("outer_radius").fail("expected more than inner_radius");
    if (b.has("profile")) s.profile = profile(b.at("profile"));
  } else {
    b.at("type").fail("unknown base '" + type + "' (rectangle, strip, disc, ring)");
  }
  return s;
}

// One surface: the shorthand `surface`, or an entry of `surfaces` (with its name).
void parse_surface(const JsonView& v, SourceBuilder& sources, SurfaceSettings& s, bool named) {
  if (named)
    v.allow_keys({"name", "source", "base", "height_scale", "position", "rotation", "scale",
                  "subdivision", "foam"});
  else
    v.allow_keys(
        {"source", "base", "height_scale", "position", "rotation", "scale", "subdivision", "foam"});
  s.source = sources.ref(v.at("source"));
  const int W = s.source->width(), H = s.source->height();
  if (W < 2 || H < 2) v.at("source").fail("the surface needs at least 2×2 samples");
  if (v.has("base")) {
    s.base = parse_base(v.at("base"), W, H);
  } else {
    s.base.size_x = 0.01 * (W - 1), s.base.size_y = 0.01 * (H - 1);
  }
  s.shape.height_scale = v.has("height_scale") ? v.at("height_scale").number(-1e6, 1e6) : 0.05;
  if (v.has("position")) s.shape.placement.position = vec3(v.at("position"));
  if (v.has("rotation")) s.shape.placement.rotation_deg = vec3(v.at("rotation"));
  if (v.has("scale")) s.shape.placement.scale = v.at("scale").number(1e-9, 1e9);
  s.subdivision =
      v.has("subdivision") ? v.at("subdivision").integer(0, SurfaceSubdivider::kMaxLevel) : 1;
  if (v.has("foam")) {
    const JsonView f = v.at("foam");
    f.allow_keys({"from_patch", "layers", "resolution"});
    s.patch_foam = f.boolean_or("from_patch", false);
    if (f.has("resolution")) size2(f.at("resolution"), s.foam_width, s.foam_height);
    if (f.has("layers")) {
      const JsonView layers = f.at("layers");
      for (std::size_t k = 0; k < layers.size(); ++k) {
        const JsonView l = layers.at(k);
        l.allow_keys({"source", "opacity"});
        FoamLayer layer;
        layer.source = sources.ref(l.at("source"));
        if (std::fabs(layer.source->fps() - s.source->fps()) > 1e-9)
          l.at("source").fail("runs at " + number_text(layer.source->fps()) +
                              " fps, the surface at " + number_text(s.source->fps()) +
                              " (layers must share the surface's frame rate)");
        layer.opacity = l.has("opacity") ? l.at("opacity").number(0, 1) : 1.0;
        // Tiled and looped like the surface, not stretched (author/foam_layer.h).
        try {
          layer.source =
              tile_foam_layer(layer.source, W, H, s.source->frames(), std::uint64_t(k + 1));
        } catch (const Error& e) {
          l.at("source").fail(e.what());
        }
        s.foam_layers.push_back(layer);
      }
    }
  }
}

// A surface's name: it names files (surface.NAME.####.ply), so letters, digits, '_' and '-'.
std::string surface_name(const JsonView& v) {
  const std::string n = v.string();
  const bool ok =
      !n.empty() && n.size() <= 64 && n[0] != '-' && std::all_of(n.begin(), n.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
      });
  if (!ok)
    v.fail("'" + n +
           "' is not a surface name (1-64 letters, digits, '_' or '-', not starting with '-': "
           "it names the files surface.NAME.####.ply)");
  return n;
}

// `surfaces`: a list of named surfaces (the first becomes sc.surface).
void parse_surfaces(const JsonView& list, SourceBuilder& sources, Scene& sc) {
  if (list.size() == 0) list.fail("expected at least one surface");
  std::set<std::string> names;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const JsonView e = list.at(k);
    e.expect_object();
    SurfaceSettings s;
    s.name = surface_name(e.at("name"));
    if (!names.insert(s.name).second) e.at("name").fail("'" + s.name + "' is used twice");
    s.field = "surfaces[" + std::to_string(k) + "]";
    parse_surface(e, sources, s, true);
    if (k == 0)
      sc.surface = std::move(s);
    else
      sc.other_surfaces.push_back(std::move(s));
  }
}

// The surface an object names (`"surface": "NAME"`; default the first).
std::size_t object_surface(const JsonView& o, const Scene& sc) {
  if (!o.has("surface")) return 0;
  const std::string n = o.at("surface").string();
  std::string known;
  for (std::size_t k = 0; k < sc.surface_count(); ++k) {
    if (!sc.surface_at(k).name.empty() && sc.surface_at(k).name == n) return k;
    known += (k ? ", " : "") + sc.surface_at(k).name;
  }
  if (sc.surface.name.empty())
    o.at("surface").fail("the scene has one unnamed surface (name surfaces in `surfaces`)");
  o.at("surface").fail("no surface '" + n + "' (the scene's surfaces: " + known + ")");
}

ObjectSpec parse_object(const JsonView& o, std::size_t k, const fs::path& dir, const Scene& sc) {
  ObjectSpec s;
  const std::string type = o.at("type").string();
  if (type == "floating") {
    o.allow_keys({"name", "type", "model", "surface", "start", "start_world", "scale", "yaw",
                  "heading", "offset", "heading_smoothing", "max_turn_rate"});
    s.kind = ObjectKind::Floating;
  } else if (type == "anchored") {
    o.allow_keys({"name", "type", "model", "surface", "root", "root_world", "scale", "yaw",
                  "length", "max_bend", "speed_ref", "natural_frequency", "damping_ratio",
                  "response"});
    s.kind = ObjectKind::Anchored;
  } else {
    o.at("type").fail("unknown object type '" + type + "' (floating, anchored)");
  }
  s.name = o.has("name") ? o.at("name").string() : type + std::to_string(k + 1);
  s.surface = object_surface(o, sc);
  const SurfaceSettings& on = sc.surface_at(s.surface);
  s.model = existing_scene_file(o.at("model"), dir);
  const char* at = s.kind == ObjectKind::Floating ? "start" : "root";
  const std::string at_world = std::string(at) + "_world";
  if (o.has(at) == o.has(at_world)) o.fail("give one of " + std::string(at) + " or " + at_world);
  if (o.has(at)) {
    const JsonView g = o.at(at);
    s.grid = json_vec2(g);
    const int W = on.source->width(), H = on.source->height();
    if (s.grid.x < 0 || s.grid.y < 0 || s.grid.x > W - 1 || s.grid.y > H - 1)
      g.fail("outside the surface's " + size_text(W, H) + " grid");
  } else {
    s.in_world = true;
    const JsonView w = o.at(at_world);
    if (w.size() == 2) {
      const Vec2d p = json_vec2(w);
      s.world = {p.x, p.y, on.shape.placement.position.z};
    } else {
      s.world = vec3(w);
    }
  }
  s.scale = o.has("scale") ? o.at("scale").number(1e-9, 1e9) : 1.0;
  s.yaw_deg = o.has("yaw") ? o.at("yaw").number(-360, 360) : 0.0;
  if (s.kind == ObjectKind::Floating) {
    const std::string h = o.string_or("heading", "fixed");
    if (h != "fixed" && h != "flow") o.at("heading").fail("expected \"fixed\" or \"flow\"");
    s.heading = h == "flow" ? Heading::Flow : Heading::Fixed;
    s.offset = o.has("offset") ? o.at("offset").number(-1e6, 1e6) : 0.0;
    if (o.has("heading_smoothing"))
      s.heading_smoothing_s = o.at("heading_smoothing").number(0, 1e3);
    if (o.has("max_turn_rate")) s.max_turn_rate_deg = o.at("max_turn_rate").number(1e-3, 1e5);
  } else {
    s.length = o.has("length") ? o.at("length").number(1e-9, 1e9) : 1.0;
    s.max_bend_deg = o.has("max_bend") ? o.at("max_bend").number(0, 90) : 45.0;
    s.speed_ref = o.has("speed_ref") ? o.at("speed_ref").number(1e-9, 1e9) : 0.5;
    // `response` (per frame) is deprecated: it stands for a critically damped spring.
    if (o.has("response") && (o.has("natural_frequency") || o.has("damping_ratio")))
      o.at("response")
          .fail(
              "deprecated per-frame lag; give natural_frequency and damping_ratio instead, not "
              "both");
    if (o.has("response")) s.response = o.at("response").number(1e-6, 1);
    if (o.has("natural_frequency"))
      s.natural_frequency_hz = o.at("natural_frequency").number(1e-3, 1e3);
    if (o.has("damping_ratio")) s.damping_ratio = o.at("damping_ratio").number(0.01, 100);
  }
  return s;
}

void parse_camera(const JsonView& v, CameraSettings& c) {
  v.allow_keys({"position", "look_at", "up", "fov", "aperture", "focus_distance"});
  if (v.has("position")) c.position = vec3(v.at("position"));
  if (v.has("look_at")) c.look_at = vec3(v.at("look_at"));
  if (v.has("up")) c.up = vec3(v.at("up"));
  if (length(c.position - c.look_at) < 1e-12) v.at("look_at").fail("equals the camera position");
  // The same test as the renderer's camera (render/camera.cpp), so that it never fails later.
  const Vec3d f = c.look_at - c.position;
  if (!(length(c.up) >= 1e-12) && v.has("up")) v.at("up").fail("must not be zero");
  if (!(length(cross(f, c.up)) >= 1e-9 * length(f) * length(c.up))) {
    if (v.has("up")) v.at("up").fail("must not be parallel to the viewing direction");
    v.fail(
        "the default up [0, 0, 1] is parallel to the viewing direction (the camera looks "
        "straight down or up): give camera.up");
  }
  if (v.has("fov")) c.fov_deg = v.at("fov").number(1, 179);
  if (v.has("aperture")) c.aperture = v.at("aperture").number(0, 1e6);
  if (v.has("focus_distance")) c.focus_distance = v.at("focus_distance").number(0, 1e9);
}

void parse_environment(const JsonView& v, const fs::path& dir, EnvironmentSettings& e) {
  v.allow_keys({"sky_zenith", "sky_horizon", "hdri", "hdri_strength", "hdri_rotation", "ground",
                "ground_color", "ground_depth", "water_ior", "water_color", "water_absorption",
                "foam_color"});
  if (v.has("sky_zenith")) e.sky_zenith = color(v.at("sky_zenith"));
  if (v.has("sky_horizon")) e.sky_horizon = color(v.at("sky_horizon"));
  if (v.has("hdri")) e.hdri = existing_scene_file(v.at("hdri"), dir);
  if (v.has("hdri_strength")) e.hdri_strength = v.at("hdri_strength").number(0, 1e6);
  if (v.has("hdri_rotation")) e.hdri_rotation_deg = v.at("hdri_rotation").number(-360, 360);
  e.ground = v.boolean_or("ground", e.ground);
  if (v.has("ground_color")) e.ground_color = color(v.at("ground_color"));
  if (v.has("ground_depth")) e.ground_depth = v.at("ground_depth").number(0, 1e6);
  if (v.has("water_ior")) e.water_ior = v.at("water_ior").number(1, 3);
  if (v.has("water_color")) e.water_color = color(v.at("water_color"));
  if (v.has("water_absorption")) e.water_absorption = color(v.at("water_absorption"));
  if (v.has("foam_color")) e.foam_color = color(v.at("foam_color"));
}

void parse_export(const JsonView& v, ExportSettings& e) {
  v.allow_keys({"targets", "vdb_voxel_size", "vdb_depth", "vdb_max_voxels", "exr_resolution",
                "pov_surface"});
  if (v.has("targets")) {
    const JsonView t = v.at("targets");
    static const std::set<std::string> known = {"pov", "blender", "vdb", "exr"};
    for (std::size_t k = 0; k < t.size(); ++k) {
      const std::string s = t.at(k).string();
      if (!known.count(s))
        t.at(k).fail("unknown export target '" + s + "' (pov, blender, vdb, exr)");
      e.targets.push_back(s);
    }
  }
  if (v.has("vdb_voxel_size")) e.vdb_voxel_size = v.at("vdb_voxel_size").number(1e-6, 1e6);
  if (v.has("vdb_depth")) e.vdb_depth = v.at("vdb_depth").number(1e-6, 1e6);
  if (v.has("exr_resolution")) size2(v.at("exr_resolution"), e.exr_width, e.exr_height);
  if (v.has("vdb_max_voxels")) e.vdb_max_voxels = v.at("vdb_max_voxels").number(1, 1e12);
  if (v.has("pov_surface")) {
    e.pov_surface = v.at("pov_surface").string();
    if (e.pov_surface != "mesh2" && e.pov_surface != "height_field")
      v.at("pov_surface").fail("expected \"mesh2\" or \"height_field\"");
  }
}

// Refuses a subdivision level or foam map size whose output would not fit in memory.
void check_surface_memory(const JsonView& surface, const BaseGrid& g, const SurfaceSettings& s) {
  const double k = std::ldexp(1.0, s.subdivision);
  const double vertices = (k * (g.width - 1) + 1) * (k * (g.height - 1) + 1);
  std::string need = memory_shortfall(vertices * kSubdividedBytesPerVertex);
  if (!need.empty())
    (surface.has("subdivision") ? surface.at("subdivision") : surface)
        .fail("level " + std::to_string(s.subdivision) + " of a " + size_text(g.width, g.height) +
              " grid " + need);
  // foam.####.exr: the map and its copy on the writer thread, in floats.
  need = memory_shortfall(double(s.foam_width) * s.foam_height * 2 * sizeof(float));
  if (!need.empty())
    surface.at("foam")
        .at("resolution")
        .fail("a " + size_text(s.foam_width, s.foam_height) + " foam map " + need);
}

}  // namespace

Scene parse_scene(const Json& j, const fs::path& file, const fs::path& dir) {
  const JsonView v(j, file.string());
  v.allow_keys({"format", "version", "name", "fps", "frames", "sources", "surface", "surfaces",
                "global_flow", "objects", "camera", "lights", "environment", "render", "set",
                "export"});
  if (v.has("format") && v.at("format").string() != "watercast-scene")
    v.at("format").fail("expected \"watercast-scene\"");
  if (v.has("version")) v.at("version").integer(1, 1);
  Scene sc;
  sc.file = file;
  sc.dir = dir;
  sc.name = v.has("name") ? v.at("name").string() : file.stem().string();
  std::unique_ptr<JsonView> sources_view;
  if (v.has("sources")) sources_view = std::make_unique<JsonView>(v.at("sources"));
  SourceBuilder sources(sources_view.get(), dir);
  sources.build_all();
  if (v.has("surface") && v.has("surfaces"))
    v.at("surfaces").fail("give surface (one surface) or surfaces (a list), not both");
  if (v.has("surfaces"))
    parse_surfaces(v.at("surfaces"), sources, sc);
  else
    parse_surface(v.at("surface"), sources, sc.surface, false);
  // The JSON of surface k, for messages.
  auto surface_view = [&](std::size_t k) {
    return v.has("surfaces") ? v.at("surfaces").at(k) : v.at("surface");
  };
  sc.sources = sources.all();
  sc.inputs = sources.patch_dirs();
  sc.inputs.push_back(file);
  if (v.has("global_flow")) {
    sc.global_flow = json_vec2(v.at("global_flow"));
    if (sc.global_flow.x != 0 || sc.global_flow.y != 0)
      for (std::size_t k = 0; k < sc.surface_count(); ++k) {
        SurfaceSettings& s = k == 0 ? sc.surface : sc.other_surfaces[k - 1];
        s.source = make_global_flow(s.source, sc.global_flow.x, sc.global_flow.y);
      }
  }
  const PatchSource& src = *sc.surface.source;
  sc.fps = src.fps();
  // The scene's frames: those every surface has (the shortest source's).
  std::size_t shortest = 0;
  for (std::size_t k = 0; k < sc.surface_count(); ++k) {
    SurfaceSettings& s = k == 0 ? sc.surface : sc.other_surfaces[k - 1];
    s.shape.fps = sc.fps;  // velocities: pixels per frame -> per second
    if (std::fabs(s.source->fps() - sc.fps) > 1e-9)
      surface_view(k).at("source").fail("runs at " + number_text(s.source->fps()) + " fps, " +
                                        sc.surface.field + ".source at " + number_text(sc.fps) +
                                        " (a scene's surfaces share one frame rate)");
    if (s.source->frames() < 1) surface_view(k).at("source").fail("has no frames");
    if (s.source->frames() < sc.surface_at(shortest).source->frames()) shortest = k;
  }
  const SurfaceSettings& last = sc.surface_at(shortest);
  if (v.has("fps")) {
    const double fps = v.at("fps").number(1e-3, 1e4);
    if (std::fabs(fps - src.fps()) > 1e-9)
      v.at("fps").fail("the scene says " + number_text(fps) + " but " + sc.surface.field +
                       ".source runs at " + number_text(src.fps()) + " fps");
  }
  sc.frames = {1, last.source->frames()};
  if (v.has("frames")) {
    const JsonView f = v.at("frames");
    try {
      sc.frames = parse_frame_range(f.string(), "frames");
    } catch (const UsageError& e) {
      f.fail(std::string(e.what()).substr(std::string("frames: ").size()));
    }
    if (sc.frames.last > last.source->frames())
      f.fail(std::to_string(sc.frames.first) + "-" + std::to_string(sc.frames.last) +
             " is past the end of " + last.field + ".source (" +
             std::to_string(last.source->frames()) + " frames)");
  }
  sc.loops = sc.frames.first == 1;
  {
    const Json sources_json = j.contains("sources") ? j.at("sources") : Json();
    for (std::size_t k = 0; k < sc.surface_count(); ++k) {
      const Json& sj = j.contains("surfaces") ? j.at("surfaces").at(k) : j.at("surface");
      sc.loops = sc.loops && sc.surface_at(k).source->frames() == sc.frames.last &&
                 source_loops(sj.value("source", Json()), sources_json);
    }
  }
  // The bases are built here once so a base that cannot carry the grid fails at load time.
  for (std::size_t k = 0; k < sc.surface_count(); ++k) {
    const SurfaceSettings& s = sc.surface_at(k);
    const BaseGrid grid = make_base_grid(s.base, s.source->width(), s.source->height(),
                                         file.string() + ": " + s.field + ".base");
    check_surface_memory(surface_view(k), grid, s);
  }
  if (v.has("objects")) {
    const JsonView objs = v.at("objects");
    std::set<std::string> names;
    for (std::size_t k = 0; k < objs.size(); ++k) {
      ObjectSpec o = parse_object(objs.at(k), k, dir, sc);
      if (!names.insert(o.name).second)
        objs.at(k).at("name").fail("'" + o.name + "' is used twice");
      sc.inputs.push_back(o.model);
      sc.objects.push_back(std::move(o));
    }
  }
  if (v.has("camera")) parse_camera(v.at("camera"), sc.camera);
  if (v.has("lights")) {
    const JsonView l = v.at("lights");
    for (std::size_t k = 0; k < l.size(); ++k) sc.lights.push_back(parse_light(l.at(k)));
  } else {
    sc.lights.push_back(LightSettings{});
  }
  if (v.has("environment")) parse_environment(v.at("environment"), dir, sc.environment);
  if (v.has("render")) {
    v.at("render").expect_object();
    sc.render = v.at("render").raw();
  }
  if (v.has("set")) {
    v.at("set").expect_array();
    sc.set = v.at("set").raw();
  }
  if (v.has("export")) parse_export(v.at("export"), sc.export_settings);
  if (!sc.environment.hdri.empty()) sc.inputs.push_back(sc.environment.hdri);
  return sc;
}

void check_output_spares_inputs(const Scene& scene, const fs::path& out) {
  for (const fs::path& in : scene.inputs) check_output_spares_input(out, in);
}

Scene load_scene(const fs::path& file) {
  const Json j = read_json_file(file);
  fs::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  return parse_scene(j, file, dir);
}

}  // namespace wc
