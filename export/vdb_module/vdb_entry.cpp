// The exported entry of watercast_vdb.so (export/vdb_module.h).
#include <openvdb/io/File.h>

#include <exception>

#include "export/vdb_module.h"
#include "export/vdb_module/vdb_water.h"

namespace wc::vdb {

namespace {

class VdbModule final : public Module {
 public:
  std::string write_water_vdb(const std::string& path, const WaterBody& body, const Mesh& surface,
                              double voxel) const override {
    try {
      const openvdb::GridPtrVec grids = make_water_grids(body, surface, voxel);
      openvdb::io::File file(path);
      file.write(grids);
      file.close();
      return "";
    } catch (const std::exception& e) {  // openvdb::Exception, std::bad_alloc
      return e.what();
    }
  }
};

}  // namespace

}  // namespace wc::vdb

extern "C" __attribute__((visibility("default"))) const wc::vdb::Module* watercast_vdb_module_v1() {
  static const wc::vdb::VdbModule m;
  return &m;
}
