// export_tests link the renderer (only the tests): the Blender and POV-Ray exports they write
// carry its water ambient, handed in as the program does (apps/main.cpp).
#include "export/render_conventions.h"
#include "render/render.h"

namespace {
const bool kAmbientSet = (wc::set_water_ambient_source(&wc::scene_water_ambient), true);
}  // namespace
