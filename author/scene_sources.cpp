// The "sources" of a scene file (docs/scenes.md): named patches and authoring operations
// (thesis Chapter 4: blend 4.1–4.5, composite 4.6, loop and extend Section 4.3, crop and
// stretch Section 4.7, global flow Section 4.4, circular resampling 4.21–4.26), each checked
// field by field before the operation is made, so an error names the field at fault.
#include <algorithm>
#include <cmath>
#include <system_error>

#include "author/circular_resample.h"
#include "author/operations.h"
#include "author/scene.h"
#include "author/shot_cache.h"
#include "core/error.h"
#include "core/limits.h"

namespace wc {

namespace fs = std::filesystem;

SourceBuilder::SourceBuilder(const JsonView* sources, fs::path dir) : dir_(std::move(dir)) {
  if (sources) {
    sources->expect_object();
    sources_ = std::make_unique<JsonView>(*sources);
  }
}

void SourceBuilder::build_all() {
  if (!sources_) return;
  for (auto it = sources_->raw().begin(); it != sources_->raw().end(); ++it)
    named(it.key(), *sources_);
}

PatchSourcePtr SourceBuilder::named(const std::string& name, const JsonView& where) {
  if (auto it = built_.find(name); it != built_.end()) return it->second;
  if (!sources_ || !sources_->has(name)) where.fail("no source named '" + name + "' in sources");
  for (const std::string& b : building_)
    if (b == name) where.fail("source '" + name + "' refers to itself (a cycle)");
  building_.push_back(name);
  PatchSourcePtr s = build(sources_->at(name));
  building_.pop_back();
  built_[name] = s;
  return s;
}

PatchSourcePtr SourceBuilder::ref(const JsonView& v) {
  if (v.raw().is_string()) return named(v.string(), v);
  if (v.raw().is_object()) return build(v);
  v.fail("expected a source name or a source definition {\"op\": ...}");
}

namespace {

std::string num(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

PatchSourcePtr open_patch(const JsonView& path_view, const fs::path& dir) {
  const fs::path p = dir / path_view.string();
  std::error_code ec;
  if (!fs::exists(p, ec)) path_view.fail("no such patch folder " + p.string());
  if (!fs::is_directory(p, ec)) path_view.fail(p.string() + " is not a patch folder");
  try {
    return std::make_shared<DiskPatchSource>(p);
  } catch (const Error& e) {
    path_view.fail(e.what());
  }
}

void same_fps(const JsonView& at, const PatchSource& s, const PatchSource& first,
              const std::string& first_name) {
  if (std::fabs(s.fps() - first.fps()) > 1e-9)
    at.fail("runs at " + num(s.fps()) + " fps, " + first_name + " at " + num(first.fps()) +
            " fps (patches combined together must share a frame rate)");
}

// Calls make() and names the definition in any error it throws.
template <typename F>
PatchSourcePtr guarded(const JsonView& def, F make) {
  try {
    return make();
  } catch (const Error& e) {
    const std::string prefix = def.file() + ": ";
    std::string m = e.what();
    if (m.rfind(prefix, 0) == 0) throw;  // already names the field
    def.fail(m);
  }
}

// A frame of every source may be computed and cached with its statistics: refused, before
// any is (and before an operation that makes large frames is built), when that would not
// fit in memory (an extend to 32768x32768...).
void check_frame_memory(const JsonView& def, double w, double h) {
  const std::string need = memory_shortfall(w * h * kSourceBytesPerPixel);
  if (!need.empty()) def.fail("a " + num(w) + "x" + num(h) + " frame " + need);
}

// The per-shot cache key of a definition ("" without a cache folder).
std::string shot_key(const JsonView& def, const JsonView* sources, const fs::path& dir) {
  return shot_cache_key(def.raw(), sources ? &sources->raw() : nullptr, dir);
}

Vec2d pair_of(const JsonView& v) {
  if (v.size() != 2) v.fail("expected [x, y]");
  return {v.at(std::size_t(0)).number(), v.at(std::size_t(1)).number()};
}

}  // namespace

PatchSourcePtr SourceBuilder::open(const JsonView& path_view) {
  PatchSourcePtr s = open_patch(path_view, dir_);
  patch_dirs_.push_back(dir_ / path_view.string());
  return s;
}

PatchSourcePtr SourceBuilder::build(const JsonView& def) {
  PatchSourcePtr s = build_op(def);
  check_frame_memory(def, s->width(), s->height());
  return s;
}

PatchSourcePtr SourceBuilder::build_op(const JsonView& def) {
  if (def.raw().is_string()) return open(def);  // shorthand: a patch path
  def.expect_object();
  const std::string op = def.at("op").string();
  if (op == "patch") {
    def.allow_keys({"op", "path"});
    return open(def.at("path"));
  }
  if (op == "crop") {
    def.allow_keys({"op", "input", "x", "y", "width", "height", "first_frame", "frames"});
    PatchSourcePtr in = ref(def.at("input"));
    const int x = def.at("x").integer(0, in->width() - 1);
    const int y = def.at("y").integer(0, in->height() - 1);
    const int w = def.has("width") ? def.at("width").integer(1, in->width() - x) : in->width() - x;
    const int h =
        def.has("height") ? def.at("height").integer(1, in->height() - y) : in->height() - y;
    const int f0 = def.has("first_frame") ? def.at("first_frame").integer(1, in->frames()) : 1;
    const int nf = def.has("frames") ? def.at("frames").integer(1, in->frames() - f0 + 1) : 0;
    return guarded(def, [&] { return make_crop(in, x, y, w, h, f0, nf); });
  }
  if (op == "stretch") {
    def.allow_keys({"op", "input", "x", "y", "time"});
    PatchSourcePtr in = ref(def.at("input"));
    const double sx = def.has("x") ? def.at("x").number(1e-3, 1e3) : 1.0;
    const double sy = def.has("y") ? def.at("y").number(1e-3, 1e3) : 1.0;
    const double st = def.has("time") ? def.at("time").number(1e-3, 1e3) : 1.0;
    check_frame_memory(def, std::round(in->width() * sx), std::round(in->height() * sy));
    return guarded(def, [&] { return make_stretch(in, sx, sy, st); });
  }
  if (op == "loop") {
    def.allow_keys({"op", "input", "overlap", "min_frames"});
    PatchSourcePtr in = ref(def.at("input"));
    const int T = in->frames();
    if (T < 2) def.at("input").fail("a loop needs at least 2 frames");
    const JsonView ov = def.at("overlap");
    if (!ov.raw().is_string() && !ov.raw().is_array()) {
      if (def.has("min_frames"))
        def.at("min_frames").fail("only with an automatic overlap (\"auto\" or [min, max])");
      const int k = ov.integer(1, T / 2);
      return guarded(def, [&] { return make_loop(in, k); });
    }
    // Automatic loop points (author/loop_points.h): the seam of least cost.
    LoopSearch q;
    if (ov.raw().is_string()) {
      if (ov.string() != "auto") ov.fail("expected a number of frames, \"auto\" or [min, max]");
      q.min_overlap = std::max(1, int(std::lround(T / 10.0)));
      q.max_overlap = std::max(q.min_overlap, T / 4);
    } else {
      if (ov.size() != 2) ov.fail("expected [min, max] frames");
      q.min_overlap = ov.at(std::size_t(0)).integer(1, T / 2);
      q.max_overlap = ov.at(std::size_t(1)).integer(q.min_overlap, T / 2);
    }
    q.min_frames = def.has("min_frames") ? def.at("min_frames").integer(1, T - 1) : (T + 1) / 2;
    const std::string key = shot_key(def, sources_.get(), dir_);  // author/shot_cache.h
    return guarded(def, [&] {
      return make_chosen_loop(
          in, cached_loop_choice(key, [&] { return choose_loop(FrameDistances(*in), q); }));
    });
  }
  if (op == "extend") {
    def.allow_keys({"op", "input", "width", "height", "overlap", "seed", "loop_frames"});
    PatchSourcePtr in = ref(def.at("input"));
    const int w = def.at("width").integer(1, 1 << 15);
    const int h = def.at("height").integer(1, 1 << 15);
    check_frame_memory(def, w, h);
    const int limit = std::min(in->width(), in->height()) - 1;
    if (limit < 1) def.at("input").fail("too small to tile");
    const int ov = def.at("overlap").integer(1, limit);
    const int seed = def.integer_or("seed", 1);
    const int lf =
        def.has("loop_frames") ? def.at("loop_frames").integer(-1, in->frames() / 2) : -1;
    const std::string key = shot_key(def, sources_.get(), dir_);  // author/shot_cache.h
    return guarded(def, [&] { return make_extend(in, w, h, ov, std::uint64_t(seed), lf, key); });
  }
  if (op == "blend") {
    def.allow_keys({"op", "inputs", "axis", "overlap", "damping_correction"});
    const JsonView inputs = def.at("inputs");
    if (inputs.size() < 2) inputs.fail("expected at least two sources to blend");
    const std::string axis_s = def.string_or("axis", "x");
    if (axis_s != "x" && axis_s != "y") def.at("axis").fail("expected \"x\" or \"y\"");
    const BlendAxis axis = axis_s == "x" ? BlendAxis::X : BlendAxis::Y;
    const bool correct = def.boolean_or("damping_correction", true);
    const JsonView ov = def.at("overlap");
    if (ov.raw().is_array() && ov.size() != inputs.size() - 1)
      ov.fail("expected " + std::to_string(inputs.size() - 1) + " overlaps, one per join");
    PatchSourcePtr acc = ref(inputs.at(std::size_t(0)));
    const PatchSourcePtr first = acc;
    const std::string key = shot_key(def, sources_.get(), dir_);  // author/shot_cache.h
    for (std::size_t k = 1; k < inputs.size(); ++k) {
      const JsonView in_view = inputs.at(k);
      PatchSourcePtr next = ref(in_view);
      same_fps(in_view, *next, *first, "inputs[0]");
      const int across_a = axis == BlendAxis::X ? acc->height() : acc->width();
      const int across_b = axis == BlendAxis::X ? next->height() : next->width();
      if (across_a != across_b)
        in_view.fail(std::string(axis == BlendAxis::X ? "height " : "width ") +
                     std::to_string(across_b) + " differs from the " + std::to_string(across_a) +
                     " it joins (a blend along " + axis_s + " needs equal " +
                     (axis == BlendAxis::X ? "heights)" : "widths)"));
      const JsonView n_view = ov.raw().is_array() ? ov.at(k - 1) : ov;
      const int n = n_view.integer();
      const int along_a = axis == BlendAxis::X ? acc->width() : acc->height();
      const int along_b = axis == BlendAxis::X ? next->width() : next->height();
      const char* dim = axis == BlendAxis::X ? " wide" : " high";
      if (n < 1) n_view.fail("expected an overlap of at least 1 pixel, got " + std::to_string(n));
      if (n > along_b)
        n_view.fail(std::to_string(n) + " px is wider than inputs[" + std::to_string(k) + "] (" +
                    std::to_string(along_b) + " px" + dim + ")");
      if (n > along_a)
        n_view.fail(std::to_string(n) + " px is wider than the patch it joins (" +
                    std::to_string(along_a) + " px" + dim + ")");
      const std::string join_key = key.empty() ? key : key + "-" + std::to_string(k);
      acc = guarded(def, [&] { return make_blend(acc, next, axis, n, correct, join_key); });
    }
    return acc;
  }
  if (op == "composite") {
    def.allow_keys({"op", "base", "inner", "x", "y", "mode", "centre", "gain", "blend"});
    PatchSourcePtr base = ref(def.at("base"));
    PatchSourcePtr inner = ref(def.at("inner"));
    same_fps(def.at("inner"), *inner, *base, "base");
    if (inner->width() > base->width() || inner->height() > base->height())
      def.at("inner").fail(std::to_string(inner->width()) + "×" + std::to_string(inner->height()) +
                           " does not fit inside the base (" + std::to_string(base->width()) + "×" +
                           std::to_string(base->height()) + ")");
    const int x = def.at("x").integer(0, base->width() - inner->width());
    const int y = def.at("y").integer(0, base->height() - inner->height());
    const std::string mode_s = def.string_or("mode", "gradient");
    if (mode_s != "gradient" && mode_s != "additive")
      def.at("mode").fail("expected \"gradient\" or \"additive\"");
    Vec2d c{0.5, 0.5};
    if (def.has("centre")) {
      c = pair_of(def.at("centre"));
      if (!(c.x > 0 && c.x < 1 && c.y > 0 && c.y < 1))
        def.at("centre").fail("expected fractions of the inner patch in (0, 1)");
    }
    const double gain = def.has("gain") ? def.at("gain").number(-100, 100) : 1.0;
    const double blend = def.has("blend") ? def.at("blend").number(0.01, 1) : 1.0;
    const CompositeMode mode =
        mode_s == "gradient" ? CompositeMode::Gradient : CompositeMode::Additive;
    const std::string key = shot_key(def, sources_.get(), dir_);  // author/shot_cache.h
    return guarded(
        def, [&] { return make_composite(base, inner, x, y, mode, c.x, c.y, gain, blend, key); });
  }
  if (op == "global_flow") {
    def.allow_keys({"op", "input", "flow"});
    PatchSourcePtr in = ref(def.at("input"));
    const Vec2d f = pair_of(def.at("flow"));
    return guarded(def, [&] { return make_global_flow(in, f.x, f.y); });
  }
  if (op == "circular") {
    def.allow_keys({"op", "input", "centre", "radius", "segments"});
    PatchSourcePtr in = ref(def.at("input"));
    CircularSpec cs;
    const Vec2d c = pair_of(def.at("centre"));
    cs.cx = c.x, cs.cy = c.y;
    cs.radius = def.at("radius").number(1, 1 << 15);
    cs.segments = def.has("segments") ? def.at("segments").integer(8, 1 << 16) : 0;
    if (!circle_fits(cs, in->width(), in->height()))
      def.at("radius").fail("a disc of radius " + num(cs.radius) + " at (" + num(cs.cx) + ", " +
                            num(cs.cy) + ") does not fit the " + std::to_string(in->width()) + "×" +
                            std::to_string(in->height()) + " input");
    return guarded(def, [&] { return make_circular(in, cs); });
  }
  if (op == "shift") {
    def.allow_keys({"op", "input", "start"});
    PatchSourcePtr in = ref(def.at("input"));
    const int start = def.at("start").integer(1, in->frames());
    return guarded(def, [&] { return make_cyclic_shift(in, start); });
  }
  def.at("op").fail("unknown operation '" + op +
                    "' (patch, crop, stretch, loop, extend, blend, composite, global_flow, "
                    "circular, shift)");
}

}  // namespace wc
