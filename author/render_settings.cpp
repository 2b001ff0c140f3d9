// The scene's `render` section (see render_settings.h).
#include "author/render_settings.h"

#include "author/scene.h"
#include "core/error.h"
#include "core/field.h"

namespace wc {

void check_resolution(int w, int h, const std::string& what, bool usage) {
  std::string why;
  if (w < 1 || h < 1)
    why = "must be at least 1x1";
  else if (w > kMaxResolution || h > kMaxResolution || double(w) * h > kMaxPixels)
    why = "over the limit (" + std::to_string(kMaxResolution) + " a side, 64 Mpixels)";
  if (why.empty()) return;
  const std::string msg = what + ": " + size_text(w, h) + " " + why;
  if (usage) throw UsageError(msg);
  throw Error(msg);
}

namespace {

template <typename E>
E choice(const JsonView& v, std::initializer_list<std::pair<const char*, E>> options) {
  const std::string s = v.string();
  std::string list;
  for (const auto& [name, e] : options) {
    if (s == name) return e;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  v.fail("unknown value '" + s + "' (" + list + ")");
}

}  // namespace

RenderSettings read_render_settings(const Json& render, const std::string& file) {
  RenderSettings r;
  if (render.is_null()) return r;
  const JsonView v(render, file, "render");
  v.expect_object();
  v.allow_keys({"resolution", "spp", "style", "max_depth", "seed", "exposure", "shutter",
                "caustics", "exr_half", "view_transform", "filter", "filter_radius",
                "transparent_background", "sampler", "clamp", "adaptive"});
  if (v.has("resolution")) {
    const JsonView res = v.at("resolution");
    if (res.size() != 2) res.fail("expected [width, height]");
    r.width = res.at(std::size_t(0)).integer(1, kMaxResolution);
    r.height = res.at(std::size_t(1)).integer(1, kMaxResolution);
    if (double(r.width) * r.height > kMaxPixels) res.fail("over 64 Mpixels");
  }
  if (v.has("spp")) r.spp = v.at("spp").integer(1, 1 << 20);
  if (v.has("style")) r.style = v.at("style").string();  // a name of render/styles.cpp's table
  if (v.has("max_depth")) r.max_depth = v.at("max_depth").integer(1, 64);
  if (v.has("seed")) r.seed = std::uint64_t(v.at("seed").integer(0, 2147483647));
  if (v.has("exposure")) r.exposure = v.at("exposure").number(-20, 20);
  if (v.has("shutter")) r.shutter = v.at("shutter").number(0, 1);
  if (v.has("caustics"))
    r.caustics = choice<Caustics>(
        v.at("caustics"),
        {{"off", Caustics::Off}, {"path", Caustics::Path}, {"manifold", Caustics::Manifold}});
  r.exr_half = v.boolean_or("exr_half", r.exr_half);
  if (v.has("view_transform"))
    r.view_transform = choice<ViewTransform>(
        v.at("view_transform"),
        {{"standard", ViewTransform::Standard}, {"filmic", ViewTransform::Filmic}});
  if (v.has("filter")) {
    r.filter =
        choice<PixelFilter>(v.at("filter"), {{"blackman-harris", PixelFilter::BlackmanHarris},
                                             {"gaussian", PixelFilter::Gaussian},
                                             {"box", PixelFilter::Box}});
    if (r.filter == PixelFilter::Box) r.filter_radius = 0.5;
  }
  if (v.has("filter_radius")) r.filter_radius = v.at("filter_radius").number(0.5, 4);
  r.transparent_background = v.boolean_or("transparent_background", r.transparent_background);
  if (v.has("sampler"))
    r.sampler = choice<SamplerChoice>(v.at("sampler"), {{"style", SamplerChoice::Style},
                                                        {"independent", SamplerChoice::Independent},
                                                        {"sobol", SamplerChoice::Sobol}});
  if (v.has("clamp")) r.clamp = v.at("clamp").number(0, 1e30);
  if (v.has("adaptive")) {
    const JsonView a = v.at("adaptive");
    a.expect_object();
    a.allow_keys({"threshold", "min_spp"});
    if (!a.has("threshold")) a.fail("expected a threshold (e.g. {\"threshold\": 0.01})");
    r.adaptive_threshold = a.at("threshold").number(0, 1);
    if (a.has("min_spp")) r.adaptive_min_spp = a.at("min_spp").integer(2, 1 << 20);
  }
  return r;
}

RenderSettings read_render_settings(const Scene& scene) {
  return read_render_settings(scene.render, scene.file.string());
}

const char* caustics_name(Caustics c) {
  return c == Caustics::Off ? "off" : c == Caustics::Path ? "path" : "manifold";
}
const char* view_transform_name(ViewTransform v) {
  return v == ViewTransform::Standard ? "standard" : "filmic";
}
const char* filter_name(PixelFilter f) {
  return f == PixelFilter::Box        ? "box"
         : f == PixelFilter::Gaussian ? "gaussian"
                                      : "blackman-harris";
}

const char* sampler_name(SamplerChoice s) {
  return s == SamplerChoice::Style ? "style" : s == SamplerChoice::Sobol ? "sobol" : "independent";
}

Json render_settings_json(const RenderSettings& s) {
  Json j = {{"resolution", Json::array({s.width, s.height})},
            {"spp", s.spp},
            {"style", s.style},
            {"max_depth", s.max_depth},
            {"rr_depth", s.rr_depth},
            {"seed", s.seed},
            {"exposure", s.exposure},
            {"shutter", s.shutter},
            {"caustics", caustics_name(s.caustics)},
            {"exr_half", s.exr_half},
            {"view_transform", view_transform_name(s.view_transform)},
            {"filter", filter_name(s.filter)},
            {"filter_radius", s.filter_radius},
            {"tile", s.tile},
            {"transparent_background", s.transparent_background},
            {"sampler", sampler_name(s.sampler)},
            {"clamp", s.clamp}};
  // Only when on: the settings (and so the images' settings hash) of a render without it are
  // those of before it existed.
  if (s.adaptive_threshold > 0)
    j["adaptive"] = {{"threshold", s.adaptive_threshold}, {"min_spp", s.adaptive_min_spp}};
  return j;
}

}  // namespace wc
