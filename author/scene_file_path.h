// A file a scene key names (a model, an HDRI), relative to the scene's folder.
#pragma once
#include <filesystem>

#include "core/json_io.h"

namespace wc {

// dir / v's string, absolute and normalised, when it names a readable regular file
// (core/input_file.h); else v.fail("no such file <path>") or the reason (a folder, a device,
// a pipe, a loop of links).
std::filesystem::path existing_scene_file(const JsonView& v, const std::filesystem::path& dir);

}  // namespace wc
