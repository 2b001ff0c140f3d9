// Frame ranges ("A-B" inclusive or "A", frames start at 1) and "####" path patterns.
#pragma once
#include <string>
#include <utility>
#include <vector>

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
// Throws UsageError("<what> <pattern>: more than one run of #") when the pattern has two runs
// of '#' (a.####.b.####.exr: only the last would be the frame number).
void check_frame_pattern(const std::string& pattern, const std::string& what);
// Replaces the (last) run of '#' by the zero-padded frame number: "a.####.exr", 7 -> "a.0007.exr".
// A pattern with no '#' is returned unchanged.
std::string expand_frame_pattern(const std::string& pattern, int frame);

// A set of frames as its runs, sorted and merged: {1..12, 15} -> {{1, 12}, {15, 15}}.
std::vector<std::pair<int, int>> frame_runs(std::vector<int> frames);
// "1-12, 15" ("none" for an empty set).
std::string format_frames(const std::vector<int>& frames);
// The frames of r not in `kept`, in order.
std::vector<int> frames_missing(const FrameRange& r, const std::vector<int>& kept);
// The one line a resumed run prints: "resume: kept frames 1-12, 15 (13-14 written anew)";
// `verb` names what happens to the others ("written", "rendered").
std::string resume_summary(const FrameRange& r, const std::vector<int>& kept,
                           const std::string& verb = "written");

}  // namespace wc
