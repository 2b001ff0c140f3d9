// The Blender scripts of `--to blender` (export_blender.cpp writes them into the export folder):
// load.py (builds the scene, its command line) and watercast_look.py (materials, world,
// lighting, render settings; load.py imports it), export/load.py and export/watercast_look.py
// embedded at build time (export/CMakeLists.txt).
#pragma once

namespace wc {
extern const char* const kBlenderLoadPy;
extern const char* const kBlenderLookPy;
}  // namespace wc
