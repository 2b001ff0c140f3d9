// Frame ranges ("A-B" inclusive or "A", frames start at 1) and "####" path patterns.
#pragma once
#include <string>

namespace wc {

struct FrameRange {
  int first = 1;
  int last = 1;
  int count() const { return last - first + 1; }
  bool contains(int f) const { return f >= first && f <= last; }
};

// Parses "A-B" or "A". Throws UsageError naming `what` (e.g. "--frames") on a bad range.
FrameRange parse_frame_range(const std::string& text, const std::string& what = "--frames");

// Checks that r lies inside 1..available; throws Error naming `what` otherwise.
void check_frame_range(const FrameRange& r, int available, const std::string& what = "--frames");

// True when the path has a run of '#'.
bool has_frame_pattern(const std::string& pattern);
// Replaces the (last) run of '#' by the zero-padded frame number: "a.####.exr", 7 -> "a.0007.exr".
// A pattern with no '#' is returned unchanged.
std::string expand_frame_pattern(const std::string& pattern, int frame);

}  // namespace wc
