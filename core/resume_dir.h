// A resumable output folder (docs/reliability.md "Resume"). The folder is built at a fixed
// hidden name beside the target, `.<name>.partial/`, and renamed into place when complete
// (an existing target is replaced only then). Every file inside is written under a hidden
// temporary name and renamed (AtomicFile), so after a `kill -9` the partial folder holds only
// complete files plus hidden temporaries. A manifest, `.resume.json`, records everything the
// output depends on (`key`); a later run with resume = true keeps the complete files when the
// key is the same and refuses (one line, exit 1) when it differs. Without resume a stale
// partial folder is emptied and the run starts over. A run that fails with an error (an
// exception) removes the partial folder, so a failed command leaves nothing; only a killed
// one leaves something to resume. The partial folder is locked (flock) while a run uses it,
// so two runs cannot write the same output at once.
#pragma once
#include <filesystem>
#include <string>

#include "core/json_io.h"

namespace wc {

namespace fs = std::filesystem;

class ResumableDir {
 public:
  // command names the verb ("recon", "author"); key: everything the output depends on.
  ResumableDir(fs::path target, const std::string& command, const Json& key, bool resume);
  ~ResumableDir();
  ResumableDir(const ResumableDir&) = delete;
  ResumableDir& operator=(const ResumableDir&) = delete;

  // Where to write.
  const fs::path& dir() const { return dir_; }
  const fs::path& target() const { return target_; }
  // True when an interrupted run's files are being reused.
  bool resumed() const { return resumed_; }
  // A complete file of the output (renamed into place, by this run or an interrupted one).
  bool has(const std::string& name) const;
  // Private state kept for a resume (removed at commit): `.resume.<what>` in dir().
  fs::path state_path(const std::string& what) const { return dir_ / (".resume." + what); }
  // Removes the hidden files (state, temporaries) and renames the folder into place.
  void commit();

 private:
  void release();
  fs::path target_, dir_;
  int lock_fd_ = -1;
  bool resumed_ = false, committed_ = false;
};

// `.<name>.partial` beside target.
fs::path partial_dir_for(const fs::path& target);
// What identifies a file's content cheaply: absolute path, size, modification time (ns).
Json file_identity(const fs::path& file);
// What identifies an input cheaply, for a resume key: a file's file_identity; a folder's (a
// patch: patch.json and its frames) path, the number of files in it and a hash of every one's
// file_identity (name, size, modification time; hidden files, which are temporaries, left
// out), so touching or replacing any file of a patch changes it.
Json input_identity(const fs::path& path);
// The running program (its size and modification time): a rebuilt program may compute
// different numbers, so its output is not mixed with an earlier one's.
Json program_identity();
// FNV-1a (64-bit) of a file's bytes, as 16 hex digits.
std::string file_hash(const fs::path& file);
std::string text_hash(const std::string& text);

}  // namespace wc
