#include "apps/farm_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>

namespace wc {
namespace {

namespace fs = std::filesystem;

struct Farm {
  fs::path dir = fs::temp_directory_path() / ("farm_report_test." + std::to_string(::getpid()));
  FarmPaths paths = farm_paths_for(dir / "b.####.png");
  std::vector<FarmChunk> chunks = split_frames_by_tasks({1, 8}, 4);
  Farm() { fs::create_directories(paths.log_dir); }
  ~Farm() { fs::remove_all(dir); }
  void status(int task, const std::string& text) {
    std::ofstream(farm_task_status(paths, task)) << text;
  }
};

TEST(FarmReport, NamesEachTasksOutcome) {
  Farm f;
  f.status(1, "job 9 task 1 host n1 frames 1-2 start 100 end 130 rc 0\n");
  f.status(2, "job 9 task 2 host n2 frames 3-4 start 100 end 101 rc 1\n");
  f.status(3, "job 9 task 3 host n1 frames 5-6 start 100\n");             // cancelled
  f.status(4, "job 8 task 4 host n1 frames 7-8 start 90 end 99 rc 0\n");  // an earlier job
  const std::set<int> have = {1, 2, 5, 7, 8};
  const auto r = farm_reports("9", f.chunks, f.paths, [&](int fr) { return have.count(fr) > 0; });
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(r[0].ok);
  EXPECT_EQ(r[0].state, "ok");
  EXPECT_EQ(r[0].done, 2);
  EXPECT_FALSE(r[1].ok);
  EXPECT_EQ(r[1].state, "failed (exit 1)");
  EXPECT_EQ(r[1].done, 0);
  EXPECT_FALSE(r[2].ok);
  EXPECT_EQ(r[2].done, 1);
  EXPECT_NE(r[2].state.find("interrupted"), std::string::npos);
  EXPECT_TRUE(r[3].ok);  // its frames exist though this job did not run it
  EXPECT_FALSE(r[3].status.present);
  const std::string table = format_farm_reports("9", r);
  EXPECT_NE(table.find("    1  1-2          2/2             30  n1"), std::string::npos) << table;
  EXPECT_NE(table.find("5 of 8 frame(s) done"), std::string::npos) << table;
  const std::string why = farm_failure(r);
  EXPECT_EQ(why, "task 2 (frames 3-4) failed (exit 1), 2 frame(s) missing; log: " +
                     farm_task_log(f.paths, 2).string() + " (and 1 more failed task(s))");
}

TEST(FarmReport, AllFramesThereIsNoFailure) {
  Farm f;
  for (const auto& c : f.chunks)
    f.status(c.task,
             "job 3 task " + std::to_string(c.task) + " host h frames x start 1 end 2 rc 0\n");
  const auto r = farm_reports("3", f.chunks, f.paths, [](int) { return true; });
  EXPECT_EQ(farm_failure(r), "");
  // A frame missing though the task said it succeeded is still a failure.
  const auto m = farm_reports("3", f.chunks, f.paths, [](int fr) { return fr != 6; });
  EXPECT_NE(farm_failure(m).find("task 3 (frames 5-6) ended without its frames"), std::string::npos)
      << farm_failure(m);
}

}  // namespace
}  // namespace wc
