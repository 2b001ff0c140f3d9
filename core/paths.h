// Path checks shared by the verbs that replace an output folder.
#pragma once
#include <filesystem>
#include <string>

namespace wc {

// True when `p` is `dir` or lies inside it (both made absolute and normal, links resolved
// where they exist).
bool path_inside(const std::filesystem::path& p, const std::filesystem::path& dir);

// Throws Error("<output>: is or contains the input <input>; ...") when replacing the folder
// `output` would delete or overwrite `input` (a verb reads its inputs lazily while it writes).
void check_output_spares_input(const std::filesystem::path& output,
                               const std::filesystem::path& input);

}  // namespace wc
