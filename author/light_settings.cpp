// The light types' scene keys (light_settings.h): one table line per type.
#include "author/light_settings.h"

#include <iterator>
#include <string>

#include "author/scene_values.h"

namespace wc {

namespace {

using scene_json::color;
using scene_json::vec3;

// The keys every light has: its colour and intensity.
void read_common(const JsonView& v, LightSettings& l) {
  if (v.has("color")) l.color = color(v.at("color"));
  if (v.has("intensity")) l.intensity = v.at("intensity").number(0, 1e9);
}

// sun: direction (the way light travels), angle (apparent diameter, degrees).
void read_sun(const JsonView& v, LightSettings& l) {
  if (v.has("direction")) {
    l.direction = vec3(v.at("direction"));
    if (length(l.direction) < 1e-12) v.at("direction").fail("must not be zero");
  }
  read_common(v, l);
  if (v.has("angle")) l.angle_deg = v.at("angle").number(0, 90);
}

// point: position.
void read_point(const JsonView& v, LightSettings& l) {
  if (v.has("position")) l.position = vec3(v.at("position"));
  read_common(v, l);
}

struct LightKeys {
  const char* type;     // lights[i].type
  const char* keys[6];  // its keys besides `type` (the rest null)
  void (*read)(const JsonView& v, LightSettings& l);
};

const LightKeys kLightKeys[] = {
    {"sun", {"direction", "color", "intensity", "angle"}, read_sun},
    {"point", {"position", "color", "intensity"}, read_point},
};

// "\"sun\" or \"point\"": the table's types, for the error naming them.
std::string type_names() {
  std::string s;
  const std::size_t n = std::size(kLightKeys);
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) s += k + 1 == n ? " or " : ", ";
    s.append(1, '"').append(kLightKeys[k].type).append(1, '"');
  }
  return s;
}

}  // namespace

LightSettings parse_light(const JsonView& v) {
  v.expect_object();
  LightSettings l;
  l.type = v.string_or("type", "sun");
  for (const LightKeys& e : kLightKeys) {
    if (l.type != e.type) continue;
    for (auto it = v.raw().begin(); it != v.raw().end(); ++it) {
      bool ok = it.key() == "type";
      for (const char* k : e.keys) ok = ok || (k && it.key() == k);
      if (!ok) v.at(it.key()).fail("unknown key");
    }
    e.read(v, l);
    return l;
  }
  v.at("type").fail("expected " + type_names());
}

}  // namespace wc
