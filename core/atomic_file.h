// Atomic output: write to a temporary name beside the target, rename on commit(). If the
// object is destroyed without commit() (an error, an exception), the temporary is removed,
// so a failed command leaves nothing behind.
#pragma once
#include <filesystem>

namespace wc {

namespace fs = std::filesystem;

class AtomicFile {
 public:
  explicit AtomicFile(fs::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where to write. Its extension equals the target's (libraries pick formats by it).
  const fs::path& temp() const { return temp_; }
  const fs::path& target() const { return target_; }
  void commit();

 private:
  fs::path target_, temp_;
  bool committed_ = false;
};

// The same for a directory (a patch folder, an author output folder). An existing target is
// replaced only at commit().
class AtomicDir {
 public:
  explicit AtomicDir(fs::path target);
  ~AtomicDir();
  AtomicDir(const AtomicDir&) = delete;
  AtomicDir& operator=(const AtomicDir&) = delete;

  const fs::path& temp() const { return temp_; }
  const fs::path& target() const { return target_; }
  void commit();

 private:
  fs::path target_, temp_;
  bool committed_ = false;
};

// "." + the target's name (its stem when !whole_name) + tail, the name shortened (and a hash
// of the whole name added) where the file system's longest name (NAME_MAX) would not take it:
// a temporary fits wherever its target fits.
std::string hidden_name(const fs::path& target, const std::string& tail, bool whole_name);

// The file name every temporary of AtomicFile(target) starts with (".NAME.tmp-"; shortened
// as hidden_name does), to find a killed run's.
std::string temp_prefix(const fs::path& target);

// Throws a one-line Error when the file name is longer than the file system takes or the
// path is too long for its temporary, before any work is done (check_writable_parent
// calls it).
void check_output_name(const fs::path& output);

// Renames the folder `from` to `target`; an existing target is first moved aside under a
// hidden name (and removed after), so the new folder appears in one rename. An existing target
// must be replaceable (core/owned_files.h: nothing in it that watercast did not write).
void rename_dir_into_place(const fs::path& from, const fs::path& target);

// Throws a one-line Error when `dir` (the parent of an output) does not exist or is not
// writable, before any work is done.
void check_writable_parent(const fs::path& output);

}  // namespace wc
