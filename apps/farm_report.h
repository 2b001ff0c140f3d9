// The per-task summary of `watercast farm --wait` (docs/farm.md): for each array task its
// frames, how many of them exist, how long it ran and how it ended, from the task's status
// file (apps/farm_script.h) and the frames on disk.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "apps/farm_script.h"

namespace wc {

struct FarmTaskReport {
  FarmChunk chunk;
  int done = 0;           // frames of the chunk that exist
  FarmTaskStatus status;  // this job's run of the task (present false: it did not run)
  std::string state;      // "ok", "failed (exit 1)", "interrupted ...", "did not run"
  bool ok = false;        // every frame exists and the task did not fail
  std::string log;        // its log file
};

// One report per chunk. `frame_exists(f)` says whether frame f's output is complete; status
// files written by another job than `job` (an earlier submission) count as absent.
std::vector<FarmTaskReport> farm_reports(const std::string& job,
                                         const std::vector<FarmChunk>& chunks,
                                         const FarmPaths& paths,
                                         const std::function<bool(int)>& frame_exists);

// The table printed by --wait: task, frames, done, seconds, host, state.
std::string format_farm_reports(const std::string& job, const std::vector<FarmTaskReport>& r);

// Empty when every task is ok; else one line naming the first failed task, what is missing
// and its log, and how many other tasks failed.
std::string farm_failure(const std::vector<FarmTaskReport>& r);

}  // namespace wc
