// Whether a scene's sources loop (see scene_loops.h).
#include "author/scene_loops.h"

#include <string>

namespace wc {

namespace {

bool loops_at(const Json& def, const Json& sources, int depth) {
  if (depth > 64) return false;
  if (def.is_string()) {
    const std::string n = def.get<std::string>();
    return sources.is_object() && sources.contains(n) && loops_at(sources[n], sources, depth + 1);
  }
  if (!def.is_object()) return false;
  const std::string op = def.value("op", "");
  if (op == "loop" || op == "extend") return true;
  if (op == "crop" && (def.contains("first_frame") || def.contains("frames"))) return false;
  if (op == "stretch" && def.value("time", 1.0) != 1.0) return false;
  if (op == "retime" && !def.value("loop", false)) return false;  // its seam is a whole frame
  if (def.contains("input")) return loops_at(def["input"], sources, depth + 1);
  if (def.contains("inputs") && def["inputs"].is_array()) {
    for (const Json& r : def["inputs"])
      if (!loops_at(r, sources, depth + 1)) return false;
    return !def["inputs"].empty();
  }
  if (def.contains("base"))
    return loops_at(def["base"], sources, depth + 1) &&
           loops_at(def.value("inner", Json()), sources, depth + 1);
  return false;  // patch, recon: a clip as filmed
}

}  // namespace

bool source_loops(const Json& def, const Json& sources) {
  return loops_at(def, sources, 0);
}

}  // namespace wc
