// THE table of styles (render/style.h): one line per style. Adding a style: write
// style_NAME.cpp with make_style_NAME(), declare it and add its line here.
#include <algorithm>

#include "author/scene.h"
#include "core/error.h"
#include "render/style.h"

namespace wc {

std::unique_ptr<Style> make_style_photoreal();
std::unique_ptr<Style> make_style_clay();
std::unique_ptr<Style> make_style_normals();
std::unique_ptr<Style> make_style_toon();
std::unique_ptr<Style> make_style_height();
std::unique_ptr<Style> make_style_velocity();
std::unique_ptr<Style> make_style_wireframe();

const std::vector<StyleEntry>& style_table() {
  static const std::vector<StyleEntry> table = {
      {"photoreal", "path traced water, foam, set and objects under the scene's lights",
       make_style_photoreal},
      {"clay", "every surface grey Lambertian under the same lights (the lighting check)",
       make_style_clay},
      {"normals", "world shading normal of the first hit as colour, 0.5 (n + 1)",
       make_style_normals},
      {"toon", "cel shading: 3 bands of the key light, flat colours, ink outlines",
       make_style_toon},
      {"height", "water height above rest through the viridis ramp (range printed)",
       make_style_height},
      {"velocity", "water velocity through the Middlebury colour wheel (radius printed)",
       make_style_velocity},
      {"wireframe", "clay-shaded surface with the water mesh's triangle edges as lines",
       make_style_wireframe},
  };
  return table;
}

std::string style_names() {
  std::string s;
  for (const StyleEntry& e : style_table()) s += (s.empty() ? "" : ", ") + std::string(e.name);
  return s;
}

bool style_known(const std::string& name) {
  const auto& t = style_table();
  return std::any_of(t.begin(), t.end(), [&](const StyleEntry& e) { return name == e.name; });
}

std::unique_ptr<Style> make_style(const std::string& name) {
  for (const StyleEntry& e : style_table())
    if (name == e.name) return e.make();
  throw Error("unknown style '" + name + "' (" + style_names() + ")");
}

void check_scene_style(const Scene& scene) {
  if (!scene.render.is_object() || !scene.render.contains("style")) return;
  const JsonView render(scene.render, scene.file.string(), "render");
  const JsonView v = render.at("style");
  const std::string name = v.string();
  if (!style_known(name)) v.fail("unknown style '" + name + "' (" + style_names() + ")");
}

}  // namespace wc
