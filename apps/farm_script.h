// The Slurm array script of `watercast farm` (docs/farm.md): frames split into contiguous
// chunks, one array task per chunk, each running `watercast render|export ... --frames a-b
// --resume` with the same settings, a log and a status file per task. Plain data in, text out,
// so the script is testable without Slurm; apps/verb_farm.cpp writes, submits and watches it.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/frame_range.h"

namespace wc {

// Array task `task` (1-based, Slurm's SLURM_ARRAY_TASK_ID) renders `frames`.
struct FarmChunk {
  int task = 1;
  FrameRange frames;
};

// `tasks` contiguous chunks as even as possible (the first ones one frame longer); fewer when
// there are fewer frames than tasks. Throws UsageError when tasks < 1.
std::vector<FarmChunk> split_frames_by_tasks(FrameRange r, int tasks);
// Chunks of `per_task` frames (the last one shorter). Throws UsageError when per_task < 1.
std::vector<FarmChunk> split_frames_by_size(FrameRange r, int per_task);

// Where the farm's files go, beside the output: for "out/beauty.####.exr" the script
// "out/beauty.farm.sh" and the folder "out/beauty.farm/" with task.N.log and task.N.status.
struct FarmPaths {
  std::filesystem::path script;
  std::filesystem::path log_dir;
  std::string job_name;  // "watercast-beauty"
};
FarmPaths farm_paths_for(const std::filesystem::path& output_pattern);
std::filesystem::path farm_task_log(const FarmPaths& p, int task);
std::filesystem::path farm_task_status(const FarmPaths& p, int task);

struct FarmJob {
  std::string program;                 // absolute path of watercast
  std::vector<std::string> verb_args;  // e.g. {"render", SCENE, "-o", PATTERN, "--spp", "4"}
  bool pass_threads = true;            // add --threads $SLURM_CPUS_PER_TASK (verb_args has none)
  // Not empty: each task also gets `-o <task_output_prefix><task>` (export: a folder per task).
  std::string task_output_prefix;
  std::vector<FarmChunk> chunks;
  FarmPaths paths;
  std::string partition;   // empty: the cluster's default
  std::string time_limit;  // empty: the partition's default; else sbatch --time syntax
  int cpus_per_task = 1;
  // The per-shot cache folder (author/shot_cache.h), exported to every task as
  // WATERCAST_SHOT_CACHE; empty: none.
  std::string shot_cache;
  // The recon cache folder of this process (author/source_recon.h), exported to every task as
  // WATERCAST_RECON_CACHE so that tasks on other nodes load the patches `farm` reconstructed.
  std::string recon_cache;
};

// The script's text. Every path in it is as given (the verb makes them absolute).
std::string farm_script_text(const FarmJob& job);

// A word quoted for bash ('...', with ' as '\''): the word itself when it needs no quotes.
std::string shell_quote(const std::string& word);

// What a task's status file says: written by the task when it starts (job, task, host, frames,
// start) and rewritten when the verb returns (end, rc). A task killed mid-run (scancel, a time
// limit, a lost node) has a start and no end.
struct FarmTaskStatus {
  bool present = false;  // a status file exists
  std::string job;       // SLURM_ARRAY_JOB_ID of the run that wrote it
  std::string host;
  long long start = 0, end = 0;  // seconds since the epoch; end 0: did not finish
  bool finished = false;
  int rc = -1;
};
// Reads a status file; a missing file gives present = false; a malformed one throws Error.
FarmTaskStatus read_farm_task_status(const std::filesystem::path& file);
// Parses the text of a status file (`where` names it in errors).
FarmTaskStatus parse_farm_task_status(const std::string& text, const std::string& where);

}  // namespace wc
