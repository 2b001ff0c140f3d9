// The VDB module (docs/startup.md): OpenVDB, whose loading costs ~80 ms of CPU (boost,
// blosc, log4cplus and its own relocations), is linked only into watercast_vdb.so beside the
// executable (export/vdb_module/), opened on the first `--to vdb` frame, so every other
// command starts without it. Across the boundary go the program's plain structs (Mesh,
// WaterBody: vectors only, no code of the program is linked into the module) and an error text.
#pragma once
#include <string>

#include "core/mesh.h"
#include "export/water_body.h"

namespace wc::vdb {

class Module {
 public:
  // Writes `path` (not atomically by itself) with the grids of export/vdb_module/vdb_water.h:
  // the level set of `body`, vel and foam from `surface`, voxel size `voxel`. Returns "" or
  // why it failed.
  virtual std::string write_water_vdb(const std::string& path, const WaterBody& body,
                                      const Mesh& surface, double voxel) const = 0;

 protected:
  ~Module() = default;
};

// The module's one exported symbol; bumped whenever this interface changes.
#define WATERCAST_VDB_ENTRY "watercast_vdb_module_v1"
using VdbEntry = const Module* (*)();  // extern "C" in the module

// Opened on the first call (core/media_loader.h): WATERCAST_VDB_MODULE when set, else
// watercast_vdb.so beside the executable. Throws one-line Error when it cannot be loaded.
const Module& module();

}  // namespace wc::vdb
