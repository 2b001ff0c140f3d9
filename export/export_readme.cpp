// README.md of an export folder (see export_readme.h).
#include "export/export_readme.h"

namespace wc {

std::string export_readme(const Scene& scene, FrameRange span,
                          const std::vector<std::string>& targets,
                          const std::vector<std::string>& sections, bool set_pieces) {
  std::string list;
  for (const std::string& t : targets) list += std::string(list.empty() ? "" : ",") + t;
  std::string s = "# " + scene.name + ": watercast export\n\n" + "Frames " +
                  std::to_string(span.first) + "-" + std::to_string(span.last) + " of `" +
                  scene.file.filename().string() + "`, exported with `watercast export --to " +
                  list +
                  "`. Every target's files are in this folder, whatever the number of targets "
                  "(their names differ); `export.json` lists the targets and the frames. The "
                  "commands below run in this folder. World units, +z up.\n";
  for (const std::string& sec : sections)
    if (!sec.empty()) s += "\n" + sec;
  if (set_pieces)
    s += "\n## The set\n\n"
         "`set.obj` (one object a piece, `usemtl` its material, world units, +z up), `set.mtl` "
         "(each piece's material: `Kd 1 1 1` times `map_Kd`) and `set_NAME.png` (each piece's "
         "colour, 8-bit sRGB): the scene's procedural set pieces, the same files `watercast "
         "author` writes. The Blender and POV-Ray exports draw them; elsewhere import "
         "`set.obj` with +z up (Blender: File > Import > Wavefront (.obj), Forward Y, Up Z; "
         "Houdini: a File SOP, then rotate -90 degrees about x).\n";
  return s;
}

}  // namespace wc
