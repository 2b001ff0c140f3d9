// Input files: only a regular file (links followed) is read, never a device, a pipe or a
// socket (`render /dev/zero` would read without end), and a file is read whole only under a
// cap. Every error is one line naming the path (docs/reliability.md "Inputs").
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

namespace wc {

// Throws Error("<path>: <why>") unless `path` names a regular file that can be read: "no such
// file", "is a folder, expected <what>", "is not a regular file (a device, a pipe or a
// socket), expected <what>", "a loop of symbolic links", "permission denied", ...
void check_input_file(const std::filesystem::path& path, const std::string& what = "a file");
// The same for a folder ("is a file, expected <what>").
void check_input_dir(const std::filesystem::path& path, const std::string& what = "a folder");
// check_input_file, then the whole file, refused past `cap` bytes ("larger than 64 MiB"),
// counted as it is read (a file that grows while read is refused too).
std::string read_input_file(const std::filesystem::path& path, std::uint64_t cap,
                            const std::string& what = "a file");

}  // namespace wc
