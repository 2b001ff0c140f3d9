// Whole-string parsing of flag values. The verbs keep their flags as text (CLI11 would print
// its own messages), so that every bad value is a UsageError (exit 2) whose one line names
// the flag and the value.
#pragma once
#include <string>

#include "recon/sfs_tsai_shah.h"

namespace wc::app {

// A finite number ("+" allowed): "FLAG: 'TEXT' is not a number" otherwise.
double parse_number(const std::string& flag, const std::string& text);
// A finite float above min (min_open) or at least min: "FLAG 'TEXT': expected WHAT" otherwise.
float parse_float(const std::string& flag, const std::string& text, float min, bool min_open,
                  const char* what);
// An integer: "FLAG: 'TEXT' is not an integer" otherwise.
int parse_int(const std::string& flag, const std::string& text);
// An integer in [min, max]: "FLAG 'TEXT': expected a whole number from MIN to MAX" otherwise.
int parse_int(const std::string& flag, const std::string& text, int min, int max);
// Sx,Sy,Sz: three finite numbers, not all zero, Sz not 0 (ps = Sx/Sz, qs = Sy/Sz).
void parse_light(const std::string& flag, const std::string& text, SfsParams& p);

}  // namespace wc::app
