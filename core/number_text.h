// A number as error messages and logs give it: the shortest text that reads back as the same
// double (std::to_chars), integers in full ("1000000", not "1e+06"), "inf", "-inf", "nan".
#pragma once
#include <string>

namespace wc {

std::string number_text(double v);

}  // namespace wc
