#include "apps/farm_slurm.h"

#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <thread>

#include "core/error.h"
#include "core/progress.h"

extern char** environ;

namespace wc::app {

namespace {

std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  std::string path = getenv("PATH") ? getenv("PATH") : "";
  path += ":/usr/sbin:/usr/bin:/sbin:/bin";
  std::size_t b = 0;
  while (b <= path.size()) {
    std::size_t e = path.find(':', b);
    if (e == std::string::npos) e = path.size();
    const std::string dir = path.substr(b, e - b);
    const std::string p = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(p.c_str(), X_OK) == 0) return p;
    b = e + 1;
  }
  throw Error(name + ": not found (Slurm's client programs; Debian: apt-get install slurm-client)");
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

std::string first_line(const std::string& s) {
  const std::string t = trim(s);
  return t.substr(0, t.find('\n'));
}

}  // namespace

CommandResult run_command(const std::vector<std::string>& argv) {
  if (argv.empty()) throw Error("run_command: no program");
  const std::string prog = find_program(argv[0]);
  int out_pipe[2], err_pipe[2];
  if (::pipe(out_pipe) != 0) throw Error(argv[0] + ": cannot create a pipe");
  if (::pipe(err_pipe) != 0) {
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    throw Error(argv[0] + ": cannot create a pipe");
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out_pipe[1], 1);
  posix_spawn_file_actions_adddup2(&fa, err_pipe[1], 2);
  for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]})
    posix_spawn_file_actions_addclose(&fa, fd);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, prog.c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  CommandResult r;
  if (rc == 0) {
    pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
    std::string* dst[2] = {&r.out, &r.err};
    int open = 2;
    char buf[4096];
    while (open > 0) {
      if (::poll(fds, 2, -1) < 0) break;
      for (int i = 0; i < 2; ++i) {
        if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
        if (n > 0) {
          dst[i]->append(buf, std::size_t(n));
        } else {
          fds[i].fd = -1;
          --open;
        }
      }
    }
    int st = 0;
    while (::waitpid(pid, &st, 0) < 0) {
    }
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  }
  ::close(out_pipe[0]);
  ::close(err_pipe[0]);
  if (rc != 0) throw Error(prog + ": cannot be run");
  return r;
}

std::string sbatch_submit(const std::filesystem::path& script) {
  const CommandResult r = run_command({"sbatch", "--parsable", script.string()});
  if (r.status != 0)
    throw Error("sbatch " + script.string() + ": " +
                (trim(r.err).empty() ? "exit " + std::to_string(r.status) : first_line(r.err)));
  // --parsable prints "JOBID" or "JOBID;CLUSTER".
  const std::string id = trim(r.out).substr(0, trim(r.out).find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw Error("sbatch " + script.string() + ": unexpected answer '" + first_line(r.out) + "'");
  return id;
}

void wait_for_job(const std::string& job, double poll_s) {
  const bool show = ::isatty(2) && !Progress::quiet();
  int failures = 0;
  std::string last_err;
  for (;;) {
    const CommandResult r = run_command({"squeue", "--noheader", "--jobs=" + job, "--format=%i"});
    if (r.status == 0) {
      failures = 0;
      int left = 0;
      for (char c : r.out) left += c == '\n';
      if (left == 0) break;
      if (show) std::fprintf(stderr, "\rjob %s: %d task(s) queued or running  ", job.c_str(), left);
    } else if (r.err.find("Invalid job id") != std::string::npos) {
      break;  // already purged from the controller: finished long ago
    } else {
      last_err = first_line(r.err);
      // The controller may be briefly unreachable (a restart, a failover): retry for a while.
      if (++failures >= 30) throw Error("squeue: " + last_err + " (waiting for job " + job + ")");
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
  }
  if (show) std::fprintf(stderr, "\r%60s\r", "");
}

}  // namespace wc::app
