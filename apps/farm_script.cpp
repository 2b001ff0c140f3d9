#include "apps/farm_script.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string_view>

#include "core/error.h"

namespace wc {

namespace fs = std::filesystem;

std::vector<FarmChunk> split_frames_by_tasks(FrameRange r, int tasks) {
  if (tasks < 1) throw UsageError("--tasks " + std::to_string(tasks) + ": expected at least 1");
  const int n = r.count();
  const int t = std::min(tasks, n);
  std::vector<FarmChunk> out;
  int first = r.first;
  for (int i = 0; i < t; ++i) {
    const int len = n / t + (i < n % t ? 1 : 0);
    out.push_back({i + 1, {first, first + len - 1}});
    first += len;
  }
  return out;
}

std::vector<FarmChunk> split_frames_by_size(FrameRange r, int per_task) {
  if (per_task < 1)
    throw UsageError("--frames-per-task " + std::to_string(per_task) + ": expected at least 1");
  std::vector<FarmChunk> out;
  for (int f = r.first, task = 1; f <= r.last; f += per_task, ++task)
    out.push_back({task, {f, std::min(r.last, f + per_task - 1)}});
  return out;
}

namespace {

// The output's file name without its extension and frame number: "beauty.####.exr" ->
// "beauty"; characters Slurm or a shell could misread become '_'.
std::string output_stem(const fs::path& pattern) {
  std::string s = pattern.filename().replace_extension().string();
  std::string out;
  for (char c : s) {
    if (c == '#') continue;
    const bool plain =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    out += plain ? c : '_';
  }
  while (!out.empty() && (out.back() == '.' || out.back() == '_' || out.back() == '-'))
    out.pop_back();
  while (!out.empty() && (out.front() == '.' || out.front() == '-')) out.erase(0, 1);
  return out.empty() ? "frames" : out;
}

// A path sbatch reads from a #SBATCH line as is: no blanks, quotes, '%' or '\'.
bool sbatch_safe(const std::string& s) {
  for (char c : s)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '\'' || c == '"' || c == '%' ||
        c == '\\')
      return false;
  return !s.empty();
}

}  // namespace

FarmPaths farm_paths_for(const fs::path& output_pattern) {
  const std::string stem = output_stem(output_pattern);
  const fs::path dir = output_pattern.parent_path();
  FarmPaths p;
  p.script = dir / (stem + ".farm.sh");
  p.log_dir = dir / (stem + ".farm");
  p.job_name = "watercast-" + stem;
  return p;
}

fs::path farm_task_log(const FarmPaths& p, int task) {
  return p.log_dir / ("task." + std::to_string(task) + ".log");
}

fs::path farm_task_status(const FarmPaths& p, int task) {
  return p.log_dir / ("task." + std::to_string(task) + ".status");
}

std::string shell_quote(const std::string& word) {
  bool plain = !word.empty();
  for (char c : word)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                      std::string_view("/._-+=:,@%").find(c) != std::string_view::npos);
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string farm_script_text(const FarmJob& job) {
  if (job.chunks.empty()) throw Error("farm: no frames to render");
  if (job.cpus_per_task < 1) throw UsageError("--cpus-per-task: expected at least 1");
  const std::string logs = job.paths.log_dir.string();
  const bool slurm_log = sbatch_safe(logs);
  std::ostringstream s;
  const FarmChunk& last = job.chunks.back();
  s << "#!/bin/bash\n"
    << "# Written by `watercast farm` (docs/farm.md): frames " << job.chunks.front().frames.first
    << "-" << last.frames.last << " in " << job.chunks.size() << " Slurm array tasks.\n"
    << "# Submit with `sbatch " << job.paths.script.string() << "`; resubmitting it continues\n"
    << "# (every task renders with --resume: complete frames are kept, the rest rendered).\n"
    << "#SBATCH --job-name=" << job.paths.job_name << "\n"
    << "#SBATCH --array=1-" << last.task << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << job.cpus_per_task << "\n";
  if (!job.partition.empty()) s << "#SBATCH --partition=" << job.partition << "\n";
  if (!job.time_limit.empty()) s << "#SBATCH --time=" << job.time_limit << "\n";
  if (slurm_log)
    s << "#SBATCH --output=" << logs << "/task.%a.log\n#SBATCH --open-mode=append\n";
  else
    s << "#SBATCH --output=/dev/null\n";
  s << "set -u\n"
    << "task=${SLURM_ARRAY_TASK_ID:?submit this script with sbatch: it is an array job}\n"
    << "logs=" << shell_quote(logs) << "\n";
  if (!slurm_log) s << "exec >>\"$logs/task.$task.log\" 2>&1\n";
  if (!job.shot_cache.empty())  // computed by `watercast farm` before submission: only read
    s << "export WATERCAST_SHOT_CACHE=" << shell_quote(job.shot_cache) << "\n";
  if (!job.recon_cache.empty())  // filled by `watercast farm` loading the scene: only read
    s << "export WATERCAST_RECON_CACHE=" << shell_quote(job.recon_cache) << "\n";
  s << "case \"$task\" in\n";
  for (const FarmChunk& c : job.chunks)
    s << "  " << c.task << ") frames=" << c.frames.first << "-" << c.frames.last << " ;;\n";
  s << "  *) echo \"watercast farm: this script has no array task $task\" >&2; exit 2 ;;\n"
    << "esac\n"
    << "status=\"$logs/task.$task.status\"\n"
    << "host=$(hostname -s)\n"
    << "head=\"job ${SLURM_ARRAY_JOB_ID:-none} task $task host $host frames $frames\"\n"
    << "start=$(date +%s)\n"
    << "printf '%s start %s\\n' \"$head\" \"$start\" >\"$status.tmp.$$\" && "
       "mv -f \"$status.tmp.$$\" \"$status\"\n"
    << "echo \"watercast farm: task $task of job ${SLURM_ARRAY_JOB_ID:-none} (Slurm job "
       "${SLURM_JOB_ID:-none}) frames $frames on $host, "
       "$(date -u +%Y-%m-%dT%H:%M:%SZ)\"\n"
    << shell_quote(job.program);
  for (const std::string& a : job.verb_args) s << " " << shell_quote(a);
  if (!job.task_output_prefix.empty())
    s << " -o " << shell_quote(job.task_output_prefix) << "\"$task\"";
  s << " --frames \"$frames\" --resume";
  if (job.pass_threads) s << " --threads \"${SLURM_CPUS_PER_TASK:-1}\"";
  s << "\n"
    << "rc=$?\n"
    << "printf '%s start %s end %s rc %s\\n' \"$head\" \"$start\" \"$(date +%s)\" \"$rc\" "
       ">\"$status.tmp.$$\" && mv -f \"$status.tmp.$$\" \"$status\"\n"
    << "echo \"watercast farm: task $task exit $rc after $(( $(date +%s) - start )) s\"\n"
    << "exit $rc\n";
  return s.str();
}

FarmTaskStatus parse_farm_task_status(const std::string& text, const std::string& where) {
  FarmTaskStatus st;
  st.present = true;
  std::istringstream in(text);
  std::string key, value;
  bool has_start = false, has_end = false, has_rc = false;
  auto number = [&](const std::string& k, const std::string& v) -> long long {
    try {
      std::size_t used = 0;
      const long long n = std::stoll(v, &used);
      if (used == v.size()) return n;
    } catch (const std::exception&) {
    }
    throw Error(where + ": " + k + " '" + v + "' is not a number");
  };
  while (in >> key) {
    if (!(in >> value)) throw Error(where + ": '" + key + "' has no value");
    if (key == "job") st.job = value;
    if (key == "host") st.host = value;
    if (key == "start") st.start = number(key, value), has_start = true;
    if (key == "end") st.end = number(key, value), has_end = true;
    if (key == "rc") st.rc = int(number(key, value)), has_rc = true;
  }
  if (st.job.empty() || !has_start) throw Error(where + ": not a farm task status (no job/start)");
  st.finished = has_end && has_rc;
  return st;
}

FarmTaskStatus read_farm_task_status(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_farm_task_status(text.str(), file.string());
}

}  // namespace wc
