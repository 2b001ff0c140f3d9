// Program modules opened on first use (docs/startup.md): shared objects built beside the
// executable (bin/) that hold the code needing libraries too costly to load at every start —
// watercast_media.so (OpenImageIO, OpenCV; core/media.h) and watercast_vdb.so (OpenVDB;
// export/vdb_module.h).
#pragma once
#include <string>

namespace wc {

// Where a module is looked for: the environment variable `env_var` when set, else `file` in
// the folder of the running executable (/proc/self/exe).
std::string module_location(const char* file, const char* env_var);

// Opens the module (RTLD_NOW | RTLD_LOCAL, never closed) and returns its `entry` symbol.
// Throws one-line Error "<path>: cannot load the module (<why>), needed <purpose>" when it is
// missing or stale (no such entry: rebuild).
void* module_entry(const char* file, const char* env_var, const char* entry, const char* purpose);

}  // namespace wc
