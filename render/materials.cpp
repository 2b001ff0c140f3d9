// THE table of surface materials (render/bsdf.h): one line per material, tried in order for the
// set's and the OBJ models' materials. Adding a material: write bsdf_NAME.cpp with
// make_NAME_material(const MaterialSpec&), declare it and add its line here, before the ones it
// should win over.
#include "render/bsdf.h"

namespace wc {

std::unique_ptr<Bsdf> make_ggx_material(const MaterialSpec& m);
std::unique_ptr<Bsdf> make_lambert_material(const MaterialSpec& m);

const std::vector<MaterialEntry>& material_table() {
  static const std::vector<MaterialEntry> table = {
      {"ggx", "GGX specular lobe over a Lambertian base: a specular colour that is not black",
       [](const MaterialSpec& m) { return !is_black(m.specular); }, make_ggx_material},
      {"lambert", "Lambertian: every other material", [](const MaterialSpec&) { return true; },
       make_lambert_material},
  };
  return table;
}

std::unique_ptr<Bsdf> make_material(const MaterialSpec& m) {
  for (const MaterialEntry& e : material_table())
    if (e.takes(m)) return e.make(m);
  return make_lambert_material(m);  // not reached: the last line takes every spec
}

}  // namespace wc
