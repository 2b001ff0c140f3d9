// The rule for output folders (docs/reliability.md "Output folders"): a verb never deletes or
// replaces a file it did not write. A folder watercast writes as a whole (recon's patch,
// author's and export's folders) keeps a record, `.watercast-frames.json`, listing every entry
// it put there ("files"); an existing target is replaced only when it is empty or every entry
// in it is on its record. A folder holding anything else (the user's notes, an older output
// without the list) is refused, before any work and again just before the swap, with one line
// naming one such entry.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_io.h"

namespace wc {

// The record's name inside an output folder.
inline constexpr const char* kOutputRecord = ".watercast-frames.json";

// Every entry under `dir` (files and folders, relative, '/'-separated, sorted), the record
// itself left out.
std::vector<std::string> output_entries(const std::filesystem::path& dir);
// Throws Error("<target>: holds <entry>, which watercast did not write there; ...") unless
// `target` is missing, empty, or holds only entries its record lists.
void check_replaceable(const std::filesystem::path& target);
// Writes the record of `dir` (the folder about to be committed): `fields` (command, key,
// frames: what resume_dir.h reads) plus "files", output_entries(dir).
void write_output_record(const std::filesystem::path& dir, Json fields);

}  // namespace wc
