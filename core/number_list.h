// Comma-separated numbers of a flag's value ("10,10,48,32", "x1,y1,...,x4,y4"): every part
// must be a whole number as written, nothing around it, no empty part.
#pragma once
#include <string>
#include <vector>

namespace wc {

// Non-negative integers of at most 9 digits. False (out unspecified) when a part is not one.
bool parse_int_list(const std::string& text, std::vector<int>& out);
// Finite numbers (std::from_chars: no leading '+', no spaces). False when a part is not one.
bool parse_number_list(const std::string& text, std::vector<double>& out);

}  // namespace wc
