#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <random>
#include <system_error>

#include "core/error.h"

namespace wc {

namespace {
std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device rd;
  return std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
         std::to_string(rd() % 100000);
}

// A hidden name beside the target; files keep the target's extension (libraries pick the
// format by it).
fs::path temp_name(const fs::path& target, bool keep_ext) {
  fs::path parent = target.parent_path();
  if (parent.empty()) parent = ".";
  std::string name = ".";
  name += target.stem().string();
  name += ".tmp-";
  name += unique_suffix();
  if (keep_ext) name += target.extension().string();
  return parent / name;
}
}  // namespace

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
  rename_dir_into_place(temp_, target_);
  committed_ = true;
}

}  // namespace wc
