// load.py and watercast_look.py (see blender_load_py.h, docs/export.md "Blender"): the text of
// export/load.py and export/watercast_look.py, embedded at build time (export/CMakeLists.txt
// generates export/load_py.inc and export/watercast_look_py.inc from them).
#include "export/blender_load_py.h"

namespace wc {

const char* const kBlenderLoadPy =
#include "export/load_py.inc"
    ;

const char* const kBlenderLookPy =
#include "export/watercast_look_py.inc"
    ;

}  // namespace wc
