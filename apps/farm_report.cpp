#include "apps/farm_report.h"

#include <cstdio>

namespace wc {

std::vector<FarmTaskReport> farm_reports(const std::string& job,
                                         const std::vector<FarmChunk>& chunks,
                                         const FarmPaths& paths,
                                         const std::function<bool(int)>& frame_exists) {
  std::vector<FarmTaskReport> out;
  for (const FarmChunk& c : chunks) {
    FarmTaskReport r;
    r.chunk = c;
    r.log = farm_task_log(paths, c.task).string();
    for (int f = c.frames.first; f <= c.frames.last; ++f) r.done += frame_exists(f) ? 1 : 0;
    r.status = read_farm_task_status(farm_task_status(paths, c.task));
    if (r.status.present && r.status.job != job) r.status = FarmTaskStatus{};
    const bool all = r.done == c.frames.count();
    if (!r.status.present) {
      r.state = "did not run";
    } else if (!r.status.finished) {
      r.state = "interrupted (cancelled, out of time or node lost)";
    } else if (r.status.rc != 0) {
      r.state = "failed (exit " + std::to_string(r.status.rc) + ")";
    } else {
      r.state = all ? "ok" : "ended without its frames";
    }
    r.ok = all && (!r.status.present || (r.status.finished && r.status.rc == 0));
    if (r.ok && !r.status.present) r.state = "ok (frames already there)";
    out.push_back(std::move(r));
  }
  return out;
}

std::string format_farm_reports(const std::string& job, const std::vector<FarmTaskReport>& r) {
  std::string s = "job " + job + ": " + std::to_string(r.size()) + " task(s)\n";
  char line[512];
  std::snprintf(line, sizeof line, "%5s  %-11s  %-7s  %9s  %-12s  %s\n", "task", "frames", "done",
                "seconds", "host", "state");
  s += line;
  int frames = 0, done = 0;
  for (const FarmTaskReport& t : r) {
    const std::string fr =
        std::to_string(t.chunk.frames.first) + "-" + std::to_string(t.chunk.frames.last);
    const std::string dn = std::to_string(t.done) + "/" + std::to_string(t.chunk.frames.count());
    const std::string sec =
        t.status.finished ? std::to_string(t.status.end - t.status.start) : std::string("-");
    std::snprintf(line, sizeof line, "%5d  %-11s  %-7s  %9s  %-12s  %s\n", t.chunk.task, fr.c_str(),
                  dn.c_str(), sec.c_str(), t.status.host.empty() ? "-" : t.status.host.c_str(),
                  t.state.c_str());
    s += line;
    frames += t.chunk.frames.count();
    done += t.done;
  }
  s += std::to_string(done) + " of " + std::to_string(frames) + " frame(s) done\n";
  return s;
}

std::string farm_failure(const std::vector<FarmTaskReport>& r) {
  const FarmTaskReport* first = nullptr;
  int failed = 0;
  for (const FarmTaskReport& t : r)
    if (!t.ok) {
      ++failed;
      if (!first) first = &t;
    }
  if (!first) return {};
  const int missing = first->chunk.frames.count() - first->done;
  std::string s = "task " + std::to_string(first->chunk.task) + " (frames " +
                  std::to_string(first->chunk.frames.first) + "-" +
                  std::to_string(first->chunk.frames.last) + ") " + first->state + ", " +
                  std::to_string(missing) + " frame(s) missing; log: " + first->log;
  if (failed > 1) s += " (and " + std::to_string(failed - 1) + " more failed task(s))";
  return s;
}

}  // namespace wc
