// The text of load.py, the Blender script of `--to blender` (export_blender.cpp writes it into
// the export folder): export/load.py, embedded at build time (export/CMakeLists.txt).
#pragma once

namespace wc {
extern const char* const kBlenderLoadPy;
}
