#include "core/resume_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <system_error>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/owned_files.h"

namespace wc {

namespace {

constexpr const char* kManifest = ".resume.json";
constexpr const char* kRecord = kOutputRecord;

bool is_hidden(const fs::path& p) {
  const std::string n = p.filename().string();
  return !n.empty() && n[0] == '.';
}

// Removes every entry of dir; with keep_state, the `.resume.*` files stay (only other hidden
// files, the temporaries of an interrupted run, go).
void clear_dir(const fs::path& dir, bool hidden_only, bool keep_state) {
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (hidden_only && !is_hidden(e.path())) continue;
    if (keep_state && n.rfind(".resume.", 0) == 0) continue;
    doomed.push_back(e.path());
  }
  if (ec) throw Error(dir.string() + ": cannot read (" + ec.message() + ")");
  for (const fs::path& p : doomed) {
    fs::remove_all(p, ec);
    if (ec) throw Error(p.string() + ": cannot remove (" + ec.message() + ")");
  }
}

std::uint64_t fnv1a(std::uint64_t h, const char* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= std::uint8_t(p[i]);
    h *= 1099511628211ull;
  }
  return h;
}
constexpr std::uint64_t kFnvBasis = 14695981039346656037ull;

std::string hex64(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// The first top-level key whose value differs (for the error message).
std::string first_difference(const Json& a, const Json& b) {
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || b.at(it.key()) != it.value()) return it.key();
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!a.contains(it.key())) return it.key();
  }
  return "inputs";
}

// The manifest of a run: the key with the frame range of a frame-numbered output.
Json resume_manifest(const std::string& command, const Json& key,
                     const std::optional<FrameRange>& range) {
  Json full_key = Json::parse(key.dump());
  if (range && full_key.is_object()) full_key["frames"] = Json::array({range->first, range->last});
  return {{"format", "watercast-resume"}, {"version", 1}, {"command", command}, {"key", full_key}};
}

}  // namespace

fs::path partial_dir_for(const fs::path& target) {
  fs::path parent = target.parent_path();
  if (parent.empty()) parent = ".";
  return parent / hidden_name(target, ".partial", true);  // fits where the target's name fits
}

Json file_identity(const fs::path& file) {
  std::error_code ec;
  Json j = Json::object();
  j["path"] = fs::absolute(file, ec).lexically_normal().string();
  const auto size = fs::file_size(file, ec);
  j["bytes"] = ec ? Json() : Json(std::uint64_t(size));
  const auto mtime = fs::last_write_time(file, ec);
  j["mtime_ns"] = ec ? Json()
                     : Json(std::int64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                             mtime.time_since_epoch())
                                             .count()));
  return j;
}

Json input_identity(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return file_identity(path);
  std::vector<fs::path> files;
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
    if (!is_hidden(it->path()) && it->is_regular_file(ec)) files.push_back(it->path());
  std::sort(files.begin(), files.end());
  std::string all;
  for (const fs::path& f : files) all += file_identity(f).dump() + "\n";
  return {{"path", fs::absolute(path, ec).lexically_normal().string()},
          {"files", files.size()},
          {"identity", text_hash(all)}};
}

Json program_identity() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return Json();
  return file_identity(exe);
}

std::string file_hash(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot read");
  std::uint64_t h = kFnvBasis;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    h = fnv1a(h, buf, std::size_t(in.gcount()));
  }
  return hex64(h);
}

std::string text_hash(const std::string& text) {
  return hex64(fnv1a(kFnvBasis, text.data(), text.size()));
}

namespace {

// The frames a committed folder's record lists (empty when it has none or it is unreadable).
struct Record {
  bool present = false;
  std::string command;
  Json key;
  std::vector<int> frames;
};

Record read_record(const fs::path& target) {
  Record r;
  std::error_code ec;
  const fs::path p = target / kRecord;
  if (!fs::is_regular_file(p, ec)) return r;
  try {
    const Json j = read_json_file(p);
    if (!j.is_object() || j.value("format", "") != "watercast-frames" ||
        j.value("version", 0) != 1 || !j.contains("key") || !j.contains("frames"))
      return r;
    for (const Json& run : j.at("frames")) {
      const int a = run.at(0).get<int>(), b = run.at(1).get<int>();
      for (int t = a; t <= b && b - a < (1 << 24); ++t) r.frames.push_back(t);
    }
    r.command = j.value("command", "");
    r.key = j.at("key");
    r.present = true;
  } catch (const std::exception&) {
    return Record();  // unreadable: the folder is treated as one without a record
  }
  return r;
}

}  // namespace

bool ResumableDir::frame_complete(const fs::path& dir, int t) const {
  std::error_code ec;
  for (const std::string& f : frames_->files(t))
    if (!fs::is_regular_file(dir / f, ec)) return false;
  return true;
}

// Merge, replace or refuse an existing target (see resume_dir.h).
void ResumableDir::check_target(const Json& key) {
  std::error_code ec;
  if (!frames_ || !fs::is_directory(target_, ec)) return;
  const Record rec = read_record(target_);
  if (!rec.present) return;
  const FrameRange& r = frames_->range;
  if (rec.command == command_ && rec.key == key) {
    for (int t : rec.frames)
      if (!r.contains(t) && frame_complete(target_, t)) kept_frames_.push_back(t);
    return;
  }
  std::vector<int> outside;
  for (int t : rec.frames)
    if (!r.contains(t)) outside.push_back(t);
  if (outside.empty()) return;  // every frame it holds is written again: replaced whole
  const std::string why = rec.command != command_
                              ? "written by `watercast " + rec.command + "`"
                              : "of other inputs (" + first_difference(rec.key, key) + ")";
  throw Error(target_.string() + ": holds frames " + format_frames(rec.frames) + " " + why +
              "; this run writes " + format_frames(frames_missing(r, {})) +
              " only: write every frame it holds or remove the folder");
}

std::vector<int> ResumableDir::output_frames() const {
  std::vector<int> out = kept_frames_;
  if (frames_)
    for (int t = frames_->range.first; t <= frames_->range.last; ++t) out.push_back(t);
  std::sort(out.begin(), out.end());
  return out;
}

ResumableDir::ResumableDir(fs::path target, const std::string& command, const Json& key,
                           bool resume, std::optional<FrameFiles> frames)
    : target_(std::move(target)),
      command_(command),
      key_(Json::parse(key.dump())),
      frames_(std::move(frames)) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  check_writable_parent(target_);
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw Error(target_.string() + ": exists and is not a folder");
  check_replaceable(target_);  // nothing in it that watercast did not write (owned_files.h)
  check_target(key_);
  dir_ = partial_dir_for(target_);
  if (fs::exists(fs::symlink_status(dir_, ec)) && !fs::is_directory(fs::symlink_status(dir_, ec)))
    fs::remove(dir_, ec);
  fs::create_directory(dir_, ec);
  if (ec) throw Error(target_.string() + ": cannot create output folder (" + ec.message() + ")");
  lock_fd_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ < 0)
    throw Error(dir_.string() + ": cannot open the output folder (" +
                std::error_code(errno, std::generic_category()).message() + ")");
  // A file system without locks (ENOLCK, EINVAL) is used unlocked.
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
    release();
    throw Error(target_.string() + ": another watercast is writing it (" + dir_.string() + ")");
  }
  try {
    const Json manifest =
        resume_manifest(command, key, frames_ ? std::optional(frames_->range) : std::nullopt);
    const fs::path mpath = dir_ / kManifest;
    bool usable = false;
    if (resume && fs::is_regular_file(mpath, ec)) {
      Json old;
      try {
        old = read_json_file(mpath);
      } catch (const Error&) {
        old = Json();  // unreadable: start over
      }
      usable = old.is_object() && old.value("format", "") == "watercast-resume" &&
               old.value("version", 0) == 1 && old.value("command", "") == command &&
               old.contains("key");
      if (usable && old.at("key") != manifest.at("key"))
        throw Error("--resume: " + target_.string() +
                    ": the inputs changed since the interrupted run (" +
                    first_difference(old.at("key"), manifest.at("key")) +
                    "); run without --resume to start over");
    }
    if (usable) {
      resumed_ = true;
      clear_dir(dir_, true, true);  // the interrupted run's temporaries
      if (frames_)
        for (int t = frames_->range.first; t <= frames_->range.last; ++t)
          if (frame_complete(dir_, t)) resumed_frames_.push_back(t);
    } else {
      clear_dir(dir_, false, false);
      write_json_file(mpath, manifest);
    }
  } catch (...) {
    // A refused resume keeps the interrupted run's files for a resume with the right inputs.
    release();
    throw;
  }
}

fs::path seed_partial_dir(const fs::path& target, const std::string& command, const Json& key,
                          std::optional<FrameRange> range) {
  const fs::path dir = partial_dir_for(target);
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir.string() + ": cannot create (" + ec.message() + ")");
  write_json_file(dir / kManifest, resume_manifest(command, key, range));
  return dir;
}

void ResumableDir::release() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // also drops the lock
  lock_fd_ = -1;
}

ResumableDir::~ResumableDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  release();
}

bool ResumableDir::has(const std::string& name) const {
  std::error_code ec;
  return fs::is_regular_file(dir_ / name, ec);
}

std::string ResumableDir::kept_line() const {
  if (kept_frames_.empty()) return "";
  return target_.string() + ": kept frames " + format_frames(kept_frames_) +
         " of the existing output, writing " + format_frames(frames_missing(frames_->range, {}));
}

// The target's kept frames join the new folder (hard links: the target stays whole until the
// swap; a copy where links are not possible).
void ResumableDir::link_kept() {
  for (int t : kept_frames_)
    for (const std::string& f : frames_->files(t)) {
      const fs::path from = target_ / f, to = dir_ / f;
      std::error_code ec;
      if (fs::exists(to, ec)) continue;
      fs::create_directories(to.parent_path(), ec);
      fs::create_hard_link(from, to, ec);
      if (ec) {
        ec.clear();
        fs::copy_file(from, to, ec);
      }
      if (ec) throw Error(from.string() + ": cannot keep it (" + ec.message() + ")");
    }
}

void ResumableDir::commit() {
  clear_dir(dir_, true, false);
  link_kept();
  Json record = {{"command", command_}, {"key", key_}};
  if (frames_) {
    record["frames"] = frame_runs_json(output_frames());
  }
  write_output_record(dir_, record);
  rename_dir_into_place(dir_, target_);
  committed_ = true;
  release();
}

Json frame_runs_json(const std::vector<int>& frames) {
  Json runs = Json::array();
  for (const auto& [a, b] : frame_runs(frames)) runs.push_back(Json::array({a, b}));
  return runs;
}

}  // namespace wc
