// The table of exporters (see exporter.h): one line per target.
#include <functional>
#include <utility>

#include "core/error.h"
#include "export/exporter.h"

namespace wc {

namespace {

struct Entry {
  const char* name;
  ExporterPtr (*make)();
};

const Entry kExporters[] = {
    {"pov", make_pov_exporter},
    {"blender", make_blender_exporter},
    {"vdb", make_vdb_exporter},
    {"exr", make_exr_exporter},
};

}  // namespace

const std::vector<std::string>& exporter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Entry& e : kExporters) n.push_back(e.name);
    return n;
  }();
  return names;
}

ExporterPtr make_exporter(const std::string& name) {
  for (const Entry& e : kExporters)
    if (name == e.name) return e.make();
  std::string all;
  for (const Entry& e : kExporters) all += std::string(all.empty() ? "" : ", ") + e.name;
  throw UsageError("--to: unknown target '" + name + "' (" + all + ")");
}

}  // namespace wc
