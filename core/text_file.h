// A text file written whole through AtomicFile (core/atomic_file.h): the target appears
// complete or not at all. Error "<path>: cannot write".
#pragma once
#include <filesystem>
#include <string>

namespace wc {

void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace wc
