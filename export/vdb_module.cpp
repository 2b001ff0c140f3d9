// Opening the VDB module (see vdb_module.h) on first use.
#include "export/vdb_module.h"

#include <mutex>

#include "core/media_loader.h"

namespace wc::vdb {

const Module& module() {
  static std::mutex mutex;
  static const Module* loaded = nullptr;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!loaded)
    loaded = reinterpret_cast<VdbEntry>(module_entry("watercast_vdb.so", "WATERCAST_VDB_MODULE",
                                                     WATERCAST_VDB_ENTRY,
                                                     "to write VDB files (--to vdb)"))();
  return *loaded;
}

}  // namespace wc::vdb
