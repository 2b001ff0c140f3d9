// Talking to Slurm for `watercast farm` (docs/farm.md): its own programs (sbatch, squeue), run
// as child processes, so the farm works with any Slurm the user's shell works with
// (SLURM_CONF, the default cluster, their account) and needs no Slurm library.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace wc::app {

struct CommandResult {
  int status = -1;  // exit status; 128 + signal when killed
  std::string out, err;
};

// Runs argv[0] (looked up in PATH, then /usr/sbin and /usr/bin) with argv, capturing stdout and
// stderr. Throws Error("<program>: not found ...") when there is no such program.
CommandResult run_command(const std::vector<std::string>& argv);

// `sbatch --parsable SCRIPT`: the job id. Throws Error naming sbatch and its message.
std::string sbatch_submit(const std::filesystem::path& script);

// Polls `squeue` every `poll_s` seconds until job `job` (all its array tasks) has left the
// queue. On a terminal, shows how many tasks are still queued or running.
void wait_for_job(const std::string& job, double poll_s = 0.5);

}  // namespace wc::app
