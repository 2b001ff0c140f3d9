#include "apps/farm_script.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace wc {
namespace {

namespace fs = std::filesystem;

// Every frame of r exactly once, in order, in contiguous chunks numbered 1..n.
void expect_partition(const std::vector<FarmChunk>& c, FrameRange r) {
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c.front().frames.first, r.first);
  EXPECT_EQ(c.back().frames.last, r.last);
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i].task, int(i) + 1);
    EXPECT_GE(c[i].frames.count(), 1);
    if (i > 0) {
      EXPECT_EQ(c[i].frames.first, c[i - 1].frames.last + 1);
    }
  }
}

TEST(FarmScript, SplitsFramesIntoEvenContiguousChunks) {
  for (int first : {1, 7})
    for (int n = 1; n <= 23; ++n)
      for (int tasks = 1; tasks <= 9; ++tasks) {
        const FrameRange r{first, first + n - 1};
        const auto c = split_frames_by_tasks(r, tasks);
        expect_partition(c, r);
        EXPECT_EQ(int(c.size()), std::min(n, tasks));
        int lo = n, hi = 0;
        for (const auto& k : c)
          lo = std::min(lo, k.frames.count()), hi = std::max(hi, k.frames.count());
        EXPECT_LE(hi - lo, 1) << n << " frames in " << tasks << " tasks";
      }
  const auto six = split_frames_by_tasks({1, 6}, 3);
  EXPECT_EQ(six[1].frames.first, 3);
  EXPECT_EQ(six[1].frames.last, 4);
  EXPECT_THROW(split_frames_by_tasks({1, 6}, 0), UsageError);
}

TEST(FarmScript, SplitsFramesBySize) {
  for (int n = 1; n <= 20; ++n)
    for (int k = 1; k <= 7; ++k) {
      const FrameRange r{3, 3 + n - 1};
      const auto c = split_frames_by_size(r, k);
      expect_partition(c, r);
      EXPECT_EQ(int(c.size()), (n + k - 1) / k);
      for (std::size_t i = 0; i + 1 < c.size(); ++i) EXPECT_EQ(c[i].frames.count(), k);
    }
  EXPECT_THROW(split_frames_by_size({1, 6}, 0), UsageError);
}

TEST(FarmScript, PathsSitBesideTheOutput) {
  const FarmPaths p = farm_paths_for("/data/shot/beauty.####.exr");
  EXPECT_EQ(p.script, fs::path("/data/shot/beauty.farm.sh"));
  EXPECT_EQ(p.log_dir, fs::path("/data/shot/beauty.farm"));
  EXPECT_EQ(p.job_name, "watercast-beauty");
  EXPECT_EQ(farm_task_log(p, 3), fs::path("/data/shot/beauty.farm/task.3.log"));
  EXPECT_EQ(farm_task_status(p, 3), fs::path("/data/shot/beauty.farm/task.3.status"));
  EXPECT_EQ(farm_paths_for("out/####.png").job_name, "watercast-frames");
  EXPECT_EQ(farm_paths_for("a b/it's $x_####.png").job_name, "watercast-it_s__x");
}

TEST(FarmScript, QuotesWordsForBash) {
  EXPECT_EQ(shell_quote("/usr/bin/watercast"), "/usr/bin/watercast");
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote(""), "''");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_bash(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

struct ScriptRun {
  fs::path dir;
  FarmJob job;
  ScriptRun() {
    dir = fs::temp_directory_path() / ("farm_script_test." + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "we'ird out");
    // The "program": records its arguments one per line, exits with $FAKE_RC.
    job.program = (dir / "fake watercast").string();
    std::ofstream(job.program) << "#!/bin/bash\nprintf '%s\\n' \"$@\" >\"$ARGS_FILE\"\n"
                                  "exit ${FAKE_RC:-0}\n";
    fs::permissions(job.program, fs::perms::owner_all);
    job.paths = farm_paths_for(dir / "we'ird out" / "beauty.####.png");
    fs::create_directories(job.paths.log_dir);
    job.verb_args = {"render", "/s/scene file.json", "-o", "/o/b.####.png", "--spp", "4"};
    job.chunks = split_frames_by_tasks({1, 6}, 3);
    job.cpus_per_task = 2;
    job.partition = "gpu";
    job.time_limit = "1:00:00";
    std::ofstream(job.paths.script) << farm_script_text(job);
  }
  ~ScriptRun() { fs::remove_all(dir); }
  int task(int t, int rc) {
    return run_bash("SLURM_ARRAY_TASK_ID=" + std::to_string(t) +
                    " SLURM_ARRAY_JOB_ID=77 SLURM_CPUS_PER_TASK=2 FAKE_RC=" + std::to_string(rc) +
                    " ARGS_FILE=" + shell_quote((dir / "args").string()) + " bash " +
                    shell_quote(job.paths.script.string()) + " >/dev/null 2>&1");
  }
};

TEST(FarmScript, HeaderHasTheSlurmDirectives) {
  ScriptRun r;
  const std::string s = slurp(r.job.paths.script);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* d :
       {"#SBATCH --array=1-3\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=gpu\n",
        "#SBATCH --time=1:00:00\n", "#SBATCH --job-name=watercast-beauty\n"})
    EXPECT_NE(s.find(d), std::string::npos) << d << " missing in\n" << s;
  // A log folder with a quote cannot go on a #SBATCH line: the script redirects itself.
  EXPECT_NE(s.find("#SBATCH --output=/dev/null\n"), std::string::npos);
  EXPECT_EQ(run_bash("bash -n " + shell_quote(r.job.paths.script.string())), 0);
  FarmJob plain = r.job;
  plain.paths = farm_paths_for("/shared/shot/beauty.####.exr");
  plain.partition.clear();
  const std::string p = farm_script_text(plain);
  EXPECT_NE(p.find("#SBATCH --output=/shared/shot/beauty.farm/task.%a.log\n"), std::string::npos);
  EXPECT_EQ(p.find("--partition"), std::string::npos);
}

TEST(FarmScript, EachTaskRunsItsChunkWithResumeAndWritesItsStatus) {
  ScriptRun r;
  ASSERT_EQ(r.task(2, 0), 0);
  const std::string args = slurp(r.dir / "args");
  EXPECT_EQ(args,
            "render\n/s/scene file.json\n-o\n/o/b.####.png\n--spp\n4\n--frames\n3-4\n--resume\n"
            "--threads\n2\n");
  const FarmTaskStatus st = read_farm_task_status(farm_task_status(r.job.paths, 2));
  EXPECT_TRUE(st.present);
  EXPECT_TRUE(st.finished);
  EXPECT_EQ(st.job, "77");
  EXPECT_EQ(st.rc, 0);
  EXPECT_GE(st.end, st.start);
  EXPECT_GT(st.start, 1700000000);
  // Its log (the script's own redirection here) says what it ran.
  EXPECT_NE(slurp(farm_task_log(r.job.paths, 2)).find("frames 3-4"), std::string::npos);
  // A failing verb: the task fails with its status, which records it.
  EXPECT_EQ(r.task(3, 1), 1);
  EXPECT_EQ(read_farm_task_status(farm_task_status(r.job.paths, 3)).rc, 1);
  EXPECT_NE(slurp(r.dir / "args").find("\n--frames\n5-6\n--resume\n"), std::string::npos);
  // No such task, and no task at all (run outside an array job).
  EXPECT_EQ(r.task(4, 0), 2);
  EXPECT_NE(run_bash("bash " + shell_quote(r.job.paths.script.string()) + " 2>/dev/null"), 0);
  EXPECT_FALSE(read_farm_task_status(farm_task_status(r.job.paths, 1)).present);
}

TEST(FarmScript, ExportTasksWriteAFolderEachAndSeeTheShotCache) {
  ScriptRun r;
  r.job.verb_args = {"export", "/s/scene file.json", "--to", "pov,blender"};
  r.job.pass_threads = false;
  r.job.task_output_prefix = (r.job.paths.log_dir / "part.").string();
  r.job.shot_cache = (r.job.paths.log_dir / "cache").string();
  // The fake program also records the cache folder it was given.
  std::ofstream(r.job.program) << "#!/bin/bash\nprintf '%s\\n' \"$@\" \"$WATERCAST_SHOT_CACHE\" "
                                  ">\"$ARGS_FILE\"\n";
  std::ofstream(r.job.paths.script) << farm_script_text(r.job);
  ASSERT_EQ(r.task(2, 0), 0);
  EXPECT_EQ(slurp(r.dir / "args"), "export\n/s/scene file.json\n--to\npov,blender\n-o\n" +
                                       r.job.paths.log_dir.string() + "/part.2\n--frames\n3-4\n" +
                                       "--resume\n" + r.job.shot_cache + "\n");
}

TEST(FarmScript, ParsesStatusFiles) {
  auto st = parse_farm_task_status("job 12 task 2 host vm frames 3-4 start 100\n", "s");
  EXPECT_TRUE(st.present);
  EXPECT_FALSE(st.finished);  // killed mid-run
  EXPECT_EQ(st.host, "vm");
  st = parse_farm_task_status("job 12 task 2 host vm frames 3-4 start 100 end 160 rc 137\n", "s");
  EXPECT_TRUE(st.finished);
  EXPECT_EQ(st.rc, 137);
  EXPECT_EQ(st.end - st.start, 60);
  EXPECT_THROW(parse_farm_task_status("job 12 start x\n", "s"), Error);
  EXPECT_THROW(parse_farm_task_status("garbage\n", "s"), Error);
  EXPECT_THROW(parse_farm_task_status("", "s"), Error);
}

}  // namespace
}  // namespace wc
