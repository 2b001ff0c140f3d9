#include "core/frame_range.h"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "core/error.h"

namespace wc {

namespace {
bool parse_positive(const std::string& s, int& out) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && out >= 1;
}
}  // namespace

FrameRange parse_frame_range(const std::string& text, const std::string& what) {
  const auto bad = [&](const std::string& why) {
    return UsageError(what + ": '" + text + "' " + why);
  };
  FrameRange r;
  const auto dash = text.find('-');
  if (dash == std::string::npos) {
    if (!parse_positive(text, r.first)) throw bad("is not a frame number (frames start at 1)");
    r.last = r.first;
    return r;
  }
  if (!parse_positive(text.substr(0, dash), r.first) ||
      !parse_positive(text.substr(dash + 1), r.last))
    throw bad("is not a frame range A-B (frames start at 1)");
  if (r.last < r.first) throw bad("is reversed (end before start)");
  return r;
}

void check_frame_range(const FrameRange& r, int available, const std::string& what) {
  if (r.last > available)
    throw UsageError(what + ": " + std::to_string(r.first) + "-" + std::to_string(r.last) +
                     " is past the end (" + std::to_string(available) + " frames)");
}

bool has_frame_pattern(const std::string& pattern) {
  return pattern.find('#') != std::string::npos;
}

void check_frame_pattern(const std::string& pattern, const std::string& what) {
  const auto first = pattern.find('#');
  if (first == std::string::npos) return;
  const auto after = pattern.find_first_not_of('#', first);
  if (after != std::string::npos && pattern.find('#', after) != std::string::npos)
    throw UsageError(what + " " + pattern +
                     ": more than one run of # (one run, e.g. ####, is the frame number)");
}

std::string expand_frame_pattern(const std::string& pattern, int frame) {
  const auto end = pattern.rfind('#');
  if (end == std::string::npos) return pattern;
  auto begin = end;
  while (begin > 0 && pattern[begin - 1] == '#') --begin;
  const std::size_t width = end - begin + 1;
  std::string num = std::to_string(frame);
  if (num.size() < width) num.insert(0, width - num.size(), '0');
  return pattern.substr(0, begin) + num + pattern.substr(end + 1);
}

std::vector<std::pair<int, int>> frame_runs(std::vector<int> frames) {
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  std::vector<std::pair<int, int>> runs;
  for (int f : frames) {
    if (!runs.empty() && runs.back().second + 1 == f)
      runs.back().second = f;
    else
      runs.emplace_back(f, f);
  }
  return runs;
}

std::string format_frames(const std::vector<int>& frames) {
  std::string out;
  for (const auto& [a, b] : frame_runs(frames)) {
    if (!out.empty()) out += ", ";
    out += std::to_string(a);
    if (b != a) {  // appended, not operator+: GCC 12's -Wrestrict misfires on that
      out += '-';
      out += std::to_string(b);
    }
  }
  return out.empty() ? "none" : out;
}

std::vector<int> frames_missing(const FrameRange& r, const std::vector<int>& kept) {
  std::vector<int> out;
  for (int t = r.first; t <= r.last; ++t)
    if (std::find(kept.begin(), kept.end(), t) == kept.end()) out.push_back(t);
  return out;
}

std::string resume_summary(const FrameRange& r, const std::vector<int>& kept,
                           const std::string& verb) {
  const std::vector<int> rest = frames_missing(r, kept);
  std::string out = "resume: kept ";
  out += kept.empty() ? "no frames" : "frames ";
  if (!kept.empty()) out += format_frames(kept);
  out += " (";
  out += format_frames(rest);
  out += ' ';
  out += verb;
  out += " anew)";
  return out;
}

}  // namespace wc
