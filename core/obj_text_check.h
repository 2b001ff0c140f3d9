// What tinyobjloader lets through silently, checked on the OBJ text before it parses
// (docs/reliability.md "OBJ models"): a coordinate it cannot read as a number ("nan", "inf",
// "1e39" past a float, "abc") is taken as 0 by it, and a negative (relative) index is
// reported by it after conversion, so "f 1 2 -7" on three vertices read as "index -3".
#pragma once
#include <string>
#include <vector>

namespace wc {

// Throws Error("<name>: line N: ...") for a `v`, `vn` or `vt` line whose coordinates are not
// finite numbers a float can hold, and for a face index that is 0 or refers before the first
// vertex (negative: counted back from the vertices so far); the message gives the index as
// written and how many there are.
void check_obj_text(const std::string& text, const std::string& name);
// The file names of the `mtllib` statements, in order.
std::vector<std::string> obj_mtllibs(const std::string& text);
// Throws Error("<name>: no material (newmtl) in it") for an MTL text that defines none (a
// garbage or empty file).
void check_mtl_text(const std::string& text, const std::string& name);

}  // namespace wc
