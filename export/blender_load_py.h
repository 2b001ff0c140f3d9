// The text of load.py, the Blender script of `--to blender` (export_blender.cpp writes it into
// the export folder). Kept in its own file so the exporter stays small.
#pragma once

namespace wc {
extern const char* const kBlenderLoadPy;
}
