// load.py (see blender_load_py.h, docs/export.md "Blender"): the text of export/load.py,
// embedded at build time (export/CMakeLists.txt generates export/load_py.inc from it).
#include "export/blender_load_py.h"

namespace wc {

const char* const kBlenderLoadPy =
#include "export/load_py.inc"
    ;

}  // namespace wc
