#include "core/atomic_file.h"

#include <climits>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <random>
#include <system_error>

#include "core/error.h"
#include "core/owned_files.h"

namespace wc {

namespace {
// Fixed width (kSuffixSize characters), so that a target's temporaries share one prefix
// (temp_prefix) even where the name is shortened.
constexpr std::size_t kSuffixSize = 23;
std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device rd;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%010ld-%06u-%05u", long(::getpid()) % 10000000000L,
                counter++ % 1000000u, unsigned(rd() % 100000));
  return buf;
}

// A hidden name beside the target; files keep the target's extension (libraries pick the
// format by it). Its name fits wherever the target's fits (hidden_name).
fs::path temp_name(const fs::path& target, bool keep_ext) {
  fs::path parent = target.parent_path();
  if (parent.empty()) parent = ".";
  const std::string ext = keep_ext ? target.extension().string() : "";
  return parent / hidden_name(target, ".tmp-" + unique_suffix() + ext, !keep_ext);
}
}  // namespace

std::string hidden_name(const fs::path& target, const std::string& tail, bool whole_name) {
  std::string base = whole_name ? target.filename().string() : target.stem().string();
  // The longest file name the file system takes (255 on Linux's; pathconf where it answers).
  fs::path parent = target.parent_path();
  if (parent.empty()) parent = ".";
  long max = ::pathconf(parent.c_str(), _PC_NAME_MAX);
  if (max <= 0) max = NAME_MAX;
  const std::size_t limit = std::size_t(max);
  if (1 + base.size() + tail.size() > limit) {
    // Shortened, with a hash of the whole name so two long names do not share a temporary.
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : target.filename().string()) h = (h ^ c) * 1099511628211ull;
    char hex[18];
    std::snprintf(hex, sizeof hex, "~%016llx", static_cast<unsigned long long>(h));
    const std::size_t keep = limit > 1 + tail.size() + 17 ? limit - 1 - tail.size() - 17 : 0;
    base = base.substr(0, keep) + hex;
  }
  return "." + base + tail;
}

std::string temp_prefix(const fs::path& target) {
  const std::string ext = target.extension().string();
  const std::string name =
      hidden_name(target, ".tmp-" + std::string(kSuffixSize, '0') + ext, false);
  return name.substr(0, name.size() - kSuffixSize - ext.size());
}

void check_output_name(const fs::path& output) {
  const std::string name = output.filename().string();
  fs::path parent = output.parent_path();
  if (parent.empty()) parent = ".";
  long max = ::pathconf(parent.c_str(), _PC_NAME_MAX);
  if (max <= 0) max = NAME_MAX;
  if (name.size() > std::size_t(max))
    throw Error(output.string() + ": the file name is too long (" + std::to_string(name.size()) +
                " characters, the file system takes " + std::to_string(max) + ")");
  std::error_code ec;
  const std::string abs = fs::absolute(output, ec).string();
  // The temporary's name may be 40 characters longer than a short target's (unique_suffix).
  if (abs.size() + 40 >= PATH_MAX)
    throw Error(output.string() + ": the path is too long (" + std::to_string(abs.size()) +
                " characters, at most " + std::to_string(PATH_MAX - 41) + ")");
}

void check_writable_parent(const fs::path& output) {
  fs::path parent = output.parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw Error(output.string() + ": output folder " + parent.string() + " does not exist");
  if (::access(parent.c_str(), W_OK) != 0)
    throw Error(output.string() + ": output folder " + parent.string() + " is not writable");
  if (fs::is_directory(output, ec) && !output.has_filename())
    throw Error(output.string() + ": is a folder, expected a file name");
  check_output_name(output);
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  check_writable_parent(target_);
  std::error_code ec;
  if (fs::is_directory(target_, ec))
    throw Error(target_.string() + ": is a folder, expected a file name");
  temp_ = temp_name(target_, true);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  if (!fs::exists(temp_, ec)) throw Error(target_.string() + ": nothing was written");
  fs::rename(temp_, target_, ec);
  if (ec) throw Error(target_.string() + ": cannot write (" + ec.message() + ")");
  committed_ = true;
}

AtomicDir::AtomicDir(fs::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  check_writable_parent(target_);
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw Error(target_.string() + ": exists and is not a folder");
  check_replaceable(target_);
  temp_ = temp_name(target_, false);
  fs::create_directory(temp_, ec);
  if (ec) throw Error(target_.string() + ": cannot create output folder (" + ec.message() + ")");
}

AtomicDir::~AtomicDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

void rename_dir_into_place(const fs::path& from, const fs::path& target) {
  std::error_code ec;
  check_replaceable(target);  // again: files may have been put there while the verb ran
  if (fs::exists(target, ec)) {
    // Move the old one aside first so the new one appears in one rename.
    fs::path old = temp_name(target, false);
    fs::rename(target, old, ec);
    if (ec) throw Error(target.string() + ": cannot replace (" + ec.message() + ")");
    fs::rename(from, target, ec);
    if (ec) {
      std::error_code ec2;
      fs::rename(old, target, ec2);
      throw Error(target.string() + ": cannot write (" + ec.message() + ")");
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(from, target, ec);
    if (ec) throw Error(target.string() + ": cannot write (" + ec.message() + ")");
  }
}

void AtomicDir::commit() {
  write_output_record(temp_, Json::object());
  rename_dir_into_place(temp_, target_);
  committed_ = true;
}

}  // namespace wc
