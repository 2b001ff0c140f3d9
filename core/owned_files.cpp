#include "core/owned_files.h"

#include <algorithm>
#include <set>
#include <system_error>

#include "core/error.h"

namespace wc {

namespace fs = std::filesystem;

std::vector<std::string> output_entries(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string rel = it->path().lexically_relative(dir).generic_string();
    if (rel != kOutputRecord) out.push_back(rel);
  }
  if (ec) throw Error(dir.string() + ": cannot read (" + ec.message() + ")");
  std::sort(out.begin(), out.end());
  return out;
}

void check_replaceable(const fs::path& target) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(target, ec))) return;  // missing (or not a folder)
  const std::vector<std::string> entries = output_entries(target);
  if (entries.empty()) return;
  std::set<std::string> listed;
  const fs::path rec = target / kOutputRecord;
  if (fs::is_regular_file(fs::symlink_status(rec, ec))) {
    try {
      const Json j = read_json_file(rec);
      if (j.is_object() && j.value("format", "") == "watercast-frames" && j.contains("files") &&
          j.at("files").is_array())
        for (const Json& f : j.at("files"))
          if (f.is_string()) listed.insert(f.get<std::string>());
    } catch (const Error&) {
      listed.clear();  // unreadable: nothing in the folder is known to be ours
    }
  }
  // Named: a file of the user's where there is one (thesis.txt rather than its folder).
  std::string foreign;
  for (const std::string& e : entries)
    if (!listed.count(e) && (foreign.empty() || !fs::is_directory(target / e, ec))) {
      foreign = e;
      if (!fs::is_directory(target / e, ec)) break;
    }
  for (const std::string& e : {foreign})
    if (!e.empty())
      throw Error(target.string() + ": holds " + (target / e).string() +
                  ", which watercast did not write there; the folder is replaced as a whole, "
                  "so choose another output or move that away");
}

void write_output_record(const fs::path& dir, Json fields) {
  fields["format"] = "watercast-frames";
  fields["version"] = 1;
  fields["files"] = output_entries(dir);
  write_json_file(dir / kOutputRecord, fields);
}

}  // namespace wc
