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
//
// A frame-numbered output (author, export: FrameFiles given) also merges with an existing
// target, as a render farm writes frames: the committed folder keeps a record,
// `.watercast-frames.json` (command, key, frames). A later run onto it whose key is the same
// keeps the target's frames outside its own range (hard links into the partial folder at
// commit, so the target stays whole until the swap) and replaces those inside it. A target
// whose record has another key (other scene, settings or program) is replaced as a whole when
// this run writes every frame it holds, and refused otherwise (one line: remove it or write
// all its frames). A target without a record (older outputs) is replaced as a whole.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/frame_range.h"
#include "core/json_io.h"

namespace wc {

namespace fs = std::filesystem;

// The frames a run writes and the files of one frame (relative to the folder).
struct FrameFiles {
  FrameRange range;
  std::function<std::vector<std::string>(int)> files;
};

class ResumableDir {
 public:
  // command names the verb ("recon", "author"); key: everything the output depends on (with
  // `frames`: everything but the frame range, which is added for the resume check).
  ResumableDir(fs::path target, const std::string& command, const Json& key, bool resume,
               std::optional<FrameFiles> frames = std::nullopt);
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
  // With FrameFiles: the frames of the range an interrupted run completed (resumed() only),
  // the existing target's frames this run keeps (outside the range), and every frame the
  // committed folder will hold (sorted).
  const std::vector<int>& resumed_frames() const { return resumed_frames_; }
  const std::vector<int>& kept_frames() const { return kept_frames_; }
  std::vector<int> output_frames() const;
  // With kept frames: the line saying so, "TARGET: kept frames 1-6 of the existing output,
  // writing 7-10" (empty when it keeps none).
  std::string kept_line() const;
  // Links the kept frames' files into dir() now (hard links; a copy where links are not
  // possible), for the files a run builds from every frame the folder holds (export's point
  // cache); commit() does it for those not linked yet.
  void link_kept();
  // Private state kept for a resume (removed at commit): `.resume.<what>` in dir().
  fs::path state_path(const std::string& what) const { return dir_ / (".resume." + what); }
  // Removes the hidden files (state, temporaries) and renames the folder into place.
  void commit();

 private:
  void release();
  void check_target(const Json& key);
  bool frame_complete(const fs::path& dir, int t) const;
  fs::path target_, dir_;
  std::string command_;
  Json key_;
  std::optional<FrameFiles> frames_;
  std::vector<int> resumed_frames_, kept_frames_;
  int lock_fd_ = -1;
  bool resumed_ = false, committed_ = false;
};

// `.<name>.partial` beside target.
fs::path partial_dir_for(const fs::path& target);
// The partial folder that a ResumableDir(target, command, key, true, FrameFiles{range...})
// killed before writing any file leaves: empty but for its manifest (a run's files put there
// are then found complete by a run with resume = true). Returns the folder. `watercast farm
// --export` seeds the whole-range export with its tasks' frames this way.
fs::path seed_partial_dir(const fs::path& target, const std::string& command, const Json& key,
                          std::optional<FrameRange> range);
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
// Frames as the runs of consecutive ones (frame_runs), [[first, last], ...]: the record's
// "frames" and author.json's and export.json's "frames_present".
Json frame_runs_json(const std::vector<int>& frames);
// FNV-1a (64-bit) of a file's bytes, as 16 hex digits.
std::string file_hash(const fs::path& file);
std::string text_hash(const std::string& text);

}  // namespace wc
