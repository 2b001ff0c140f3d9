// watercast farm SCENE.json -o IMAGE_PATTERN [--frames A-B] [--tasks N | --frames-per-task K]
// [--partition P] [--time LIMIT] [--cpus-per-task C] [--submit] [--wait] (+ render's flags):
// a Slurm array script rendering the frames in chunks with `render --resume`, submitted and
// watched on request (docs/farm.md, ../shared/docs/interfaces.md). With --export T -o DIR the
// tasks run `export` instead (apps/farm_export.h). The per-shot cache (author/shot_cache.h) is
// computed here, before the script is written, and every task reads it.
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>

#include "apps/farm_export.h"
#include "apps/farm_report.h"
#include "apps/farm_script.h"
#include "apps/farm_slurm.h"
#include "apps/flag_parse.h"
#include "apps/verbs.h"
#include "author/scene.h"
#include "author/shot_cache.h"
#include "author/source_recon.h"
#include "author/surface_author.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field.h"
#include "core/frame_range.h"
#include "export/export_run.h"
#include "render/render.h"
#include "render/style.h"

namespace wc::app {

namespace fs = std::filesystem;

namespace {

struct FarmArgs {
  std::string scene, out, frames, tasks, per_task, partition, time, cpus = "1";
  std::string spp, resolution, style, threads, seed, adaptive;
  std::string exports;  // --export targets, as export's --to (empty: render)
  bool submit = false, wait = false, assemble = false;
};

// -o made absolute, without a trailing '/' (an export's folder).
fs::path out_path(const FarmArgs& a) {
  fs::path p = fs::absolute(a.out).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  return p;
}

bool only(const std::string& s, const std::string& allowed_punct) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && allowed_punct.find(c) == std::string::npos)
      return false;
  return true;
}

// Render's flags, checked for their form here so that a typo fails now, not in every task.
std::vector<std::string> render_flags(const FarmArgs& a) {
  std::vector<std::string> v;
  if (!a.spp.empty())
    v.insert(v.end(), {"--spp", std::to_string(parse_int("--spp", a.spp, 1, 1 << 20))});
  if (!a.resolution.empty()) {
    const std::size_t x = a.resolution.find('x');
    if (x == std::string::npos)
      throw UsageError("--resolution '" + a.resolution + "': expected WxH (e.g. 640x360)");
    const int w = parse_int("--resolution", a.resolution.substr(0, x), 1, 16384);
    const int h = parse_int("--resolution", a.resolution.substr(x + 1), 1, 16384);
    v.insert(v.end(), {"--resolution", size_text(w, h)});
  }
  if (!a.style.empty()) {
    if (!style_known(a.style))
      throw UsageError("--style: unknown style '" + a.style + "' (" + style_names() + ")");
    v.insert(v.end(), {"--style", a.style});
  }
  if (!a.seed.empty())
    v.insert(v.end(), {"--seed", std::to_string(parse_int("--seed", a.seed, 0, 2147483647))});
  if (!a.threads.empty())
    v.insert(v.end(), {"--threads", std::to_string(parse_int("--threads", a.threads, 1, 1024))});
  if (!a.adaptive.empty()) {
    const double t = parse_number("--adaptive", a.adaptive);
    if (t < 0 || t > 1)
      throw UsageError("--adaptive '" + a.adaptive + "': expected a threshold from 0 to 1");
    v.insert(v.end(), {"--adaptive", a.adaptive});
  }
  return v;
}

// The render settings a task will use: the scene's, with the flags passed on to it.
RenderSettings task_render_settings(const Scene& scene, const FarmArgs& a) {
  RenderSettings rs = read_render_settings(scene);
  if (!a.spp.empty()) rs.spp = parse_int("--spp", a.spp, 1, 1 << 20);
  if (!a.resolution.empty()) {
    const std::size_t x = a.resolution.find('x');
    rs.width = parse_int("--resolution", a.resolution.substr(0, x), 1, 16384);
    rs.height = parse_int("--resolution", a.resolution.substr(x + 1), 1, 16384);
    check_resolution(rs.width, rs.height, "--resolution", true);
  }
  if (!a.style.empty()) rs.style = a.style;
  if (!a.adaptive.empty()) rs.adaptive_threshold = parse_number("--adaptive", a.adaptive);
  return rs;
}

std::vector<FarmChunk> chunks_for(const FarmArgs& a, FrameRange r) {
  if (!a.tasks.empty() && !a.per_task.empty())
    throw UsageError("--tasks and --frames-per-task: give one of them");
  if (!a.tasks.empty()) return split_frames_by_tasks(r, parse_int("--tasks", a.tasks, 1, 1000000));
  const int k = a.per_task.empty() ? 1 : parse_int("--frames-per-task", a.per_task, 1, 1000000);
  return split_frames_by_size(r, k);
}

// An export's settings: the targets; render's flags do not apply.
std::vector<std::string> export_targets(const FarmArgs& a) {
  if (a.exports.empty()) {
    if (a.assemble) throw UsageError("--assemble: needs --export");
    return {};
  }
  for (const auto& [flag, v] : {std::pair{"--spp", &a.spp},
                                {"--resolution", &a.resolution},
                                {"--style", &a.style},
                                {"--seed", &a.seed},
                                {"--threads", &a.threads},
                                {"--adaptive", &a.adaptive}})
    if (!v->empty()) throw UsageError(std::string(flag) + ": a render setting (not with --export)");
  if (a.assemble && a.submit)
    throw UsageError("--assemble: not with --submit (it runs after the job)");
  try {
    return parse_export_targets({a.exports});
  } catch (const UsageError& e) {  // export's message names its --to
    std::string m = e.what();
    if (m.rfind("--to", 0) == 0) m = "--export" + m.substr(4);
    throw UsageError(m);
  }
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

FarmJob plan(const FarmArgs& a) {
  if (a.wait && !a.submit) throw UsageError("--wait: needs --submit");
  const std::vector<std::string> targets = export_targets(a);
  if (!a.partition.empty() && !only(a.partition, "_.,-"))
    throw UsageError("--partition '" + a.partition + "': not a partition name");
  if (!a.time.empty() && !(only(a.time, ":-") && a.time.find_first_of("0123456789") == 0) &&
      a.time != "UNLIMITED" && a.time != "INFINITE")
    throw UsageError("--time '" + a.time +
                     "': expected minutes, M:S, H:M:S, D-H, D-H:M or D-H:M:S (sbatch --time)");
  FarmJob job;
  job.cpus_per_task = parse_int("--cpus-per-task", a.cpus, 1, 4096);
  const std::vector<std::string> pass = render_flags(a);
  std::optional<FrameRange> range;
  if (!a.frames.empty()) range = parse_frame_range(a.frames, "--frames");
  if (a.out.empty())
    throw UsageError(targets.empty() ? "-o: expected an image pattern (beauty.####.exr)"
                                     : "-o: expected the export's folder");
  const Scene scene = load_scene(a.scene);
  const FrameRange r = range ? *range : scene.frames;
  if (range) check_frame_range(r, scene.frames.last, "--frames");
  if (targets.empty() && r.count() > 1 && !has_frame_pattern(a.out))
    throw UsageError("-o " + a.out + ": needs #### for the frame number (" +
                     std::to_string(r.count()) + " frames)");
  check_writable_parent(out_path(a));
  check_frame_pattern(a.out, "-o");

  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("/proc/self/exe: cannot find this program (" + ec.message() + ")");
  const fs::path scene_abs = fs::absolute(a.scene), out_abs = out_path(a);
  job.program = exe.string();
  job.paths = farm_paths_for(out_abs);
  if (targets.empty()) {
    job.verb_args = {"render", scene_abs.string(), "-o", out_abs.string()};
    job.verb_args.insert(job.verb_args.end(), pass.begin(), pass.end());
    job.pass_threads = a.threads.empty();
  } else {
    job.verb_args = {"export", scene_abs.string(), "--to", joined(targets)};
    job.task_output_prefix = (job.paths.log_dir / "part.").string();  // farm_export_part
    job.pass_threads = false;                                         // export has no --threads
  }
  job.chunks = chunks_for(a, r);
  // Everything a task would check, checked here (a script every task of which refuses is
  // not written): render's settings as the tasks will have them, or the export's.
  if (targets.empty()) {
    RenderJob rj;
    rj.pattern = out_abs.string();
    rj.frames = r;
    check_render_job(scene, task_render_settings(scene, a), rj);
  } else {
    check_export(scene, out_abs, targets);
  }
  // The script and the log folder: not folders / files of another kind.
  if (fs::is_directory(job.paths.script, ec))
    throw Error(job.paths.script.string() + ": is a folder, expected the job script's name");
  check_output_name(job.paths.script);
  if (fs::exists(job.paths.log_dir, ec) && !fs::is_directory(job.paths.log_dir, ec))
    throw Error(job.paths.log_dir.string() + ": exists and is not a folder (the job's logs)");
  job.shot_cache = (job.paths.log_dir / "cache").string();
  try {  // where this process reconstructs the scene's recon sources (none without a home)
    job.recon_cache = default_recon_cache_dir().string();
  } catch (const Error&) {
  }
  job.partition = a.partition;
  job.time_limit = a.time;
  return job;
}

void write_script(const FarmJob& job) {
  std::error_code ec;
  fs::create_directories(job.paths.log_dir, ec);
  if (ec)
    throw Error(job.paths.log_dir.string() + ": cannot create the log folder (" + ec.message() +
                ")");
  AtomicFile f(job.paths.script);
  {
    std::ofstream o(f.temp());
    o << farm_script_text(job);
    if (!o.flush()) throw Error(job.paths.script.string() + ": cannot write");
  }
  fs::permissions(f.temp(), fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  f.commit();
}

// The once-per-shot work (author/shot_cache.h) done in this process, before any task runs, so
// that the tasks only read it: the scene loaded with the cache on (loop points) and its first
// frame authored (the weights of every blend and composite it reads). Returns that scene.
Scene prepare_shot_cache(const FarmJob& job, const std::string& scene_file) {
  set_shot_cache_dir(fs::path(job.shot_cache));
  const ShotCacheCounts before = shot_cache_counts();
  Scene scene = load_scene(scene_file);
  {
    SurfaceAuthor sa(scene);
    sa.load(job.chunks.front().frames.first);
    sa.build(false);
  }
  const ShotCacheCounts c = shot_cache_counts();
  std::printf("shot cache %s: %d entr%s computed, %d already there\n", job.shot_cache.c_str(),
              c.computed - before.computed, c.computed - before.computed == 1 ? "y" : "ies",
              c.loaded - before.loaded);
  return scene;
}

// Whether frame f is done: its image, or (export) the complete folder of the task holding it.
bool frame_present(const FarmJob& job, bool exporting, const std::string& pattern, int f) {
  std::error_code ec;
  if (!exporting) return fs::is_regular_file(expand_frame_pattern(pattern, f), ec);
  for (const FarmChunk& c : job.chunks)
    if (f >= c.frames.first && f <= c.frames.last) return farm_export_part_done(job.paths, c.task);
  return false;
}

int wait_and_report(const FarmJob& job, const std::string& id, const std::string& pattern,
                    bool exporting) {
  wait_for_job(id);
  const auto reports = farm_reports(
      id, job.chunks, job.paths, [&](int f) { return frame_present(job, exporting, pattern, f); });
  std::fputs(format_farm_reports(id, reports).c_str(), stdout);
  std::fflush(stdout);
  const std::string why = farm_failure(reports);
  if (!why.empty()) throw Error("job " + id + ": " + why);
  return 0;
}

}  // namespace

void register_farm(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "farm", "Render the frames as a Slurm array job: write the sbatch script, submit, wait");
  static FarmArgs a;
  cmd->add_option("SCENE", a.scene, "Scene file (JSON, docs/scenes.md)")->required();
  cmd->add_option("-o,--output", a.out,
                  "Image pattern (beauty.####.exr), on a filesystem every node sees")
      ->required();
  cmd->add_option("--frames", a.frames,
                  "Frame range A-B or a single frame A (default: the scene's)");
  cmd->add_option("--tasks", a.tasks, "Array tasks: the frames split into N even chunks");
  cmd->add_option("--frames-per-task", a.per_task, "Frames per array task (default 1)");
  cmd->add_option("--partition", a.partition, "Slurm partition (default: the cluster's)");
  cmd->add_option("--time", a.time, "Time limit per task, sbatch --time syntax (e.g. 2:00:00)");
  cmd->add_option("--cpus-per-task", a.cpus, "CPUs per task, rendering threads (default 1)");
  cmd->add_flag("--submit", a.submit, "Submit the script with sbatch; prints the job id");
  cmd->add_flag("--wait", a.wait,
                "With --submit: wait for the job, print a per-task summary, exit 1 if a frame "
                "is missing");
  cmd->add_option("--spp", a.spp, "render: samples per pixel");
  cmd->add_option("--resolution", a.resolution, "render: WxH");
  cmd->add_option("--style", a.style, "render: style");
  cmd->add_option("--seed", a.seed, "render: sampler seed");
  cmd->add_option("--adaptive", a.adaptive, "render: adaptive sampling threshold (0: off)");
  cmd->add_option("--threads", a.threads,
                  "render: threads per task (default: the task's CPUs, $SLURM_CPUS_PER_TASK)");
  cmd->add_option("--export", a.exports,
                  "Export instead of render: targets as export's --to (pov, blender, vdb, exr); "
                  "-o is then the export's folder");
  cmd->add_flag("--assemble", a.assemble,
                "With --export: build the folder from the finished tasks' parts (what --wait does "
                "after the job)");
  cmd->callback([] {
    const FarmJob job = plan(a);
    const std::vector<std::string> targets = export_targets(a);
    // A call that fails before its script is written leaves no log folder it made.
    std::error_code ec;
    const bool had_logs = fs::exists(job.paths.log_dir, ec);
    struct Cleanup {
      fs::path dir;
      bool armed;
      ~Cleanup() {
        std::error_code e;
        if (armed) fs::remove_all(dir, e);
      }
    } cleanup{job.paths.log_dir, !had_logs && !a.assemble};
    const Scene scene = prepare_shot_cache(job, a.scene);
    if (a.assemble) {
      farm_export_assemble(scene, out_path(a), targets, job.chunks, job.paths);
      std::printf("assembled %s\n", out_path(a).string().c_str());
      return;
    }
    write_script(job);
    cleanup.armed = false;
    const FrameRange all{job.chunks.front().frames.first, job.chunks.back().frames.last};
    std::printf("%s: frames %d-%d in %zu array task(s), logs in %s/\n",
                job.paths.script.string().c_str(), all.first, all.last, job.chunks.size(),
                job.paths.log_dir.string().c_str());
    if (!a.submit) return;
    for (const FarmChunk& c : job.chunks) {
      std::error_code ec;
      fs::remove(farm_task_status(job.paths, c.task), ec);  // an earlier submission's
    }
    const std::string id = sbatch_submit(job.paths.script);
    std::printf("submitted job %s\n", id.c_str());
    std::fflush(stdout);
    if (!a.wait) return;
    wait_and_report(job, id, out_path(a).string(), !targets.empty());
    if (targets.empty()) return;
    farm_export_assemble(scene, out_path(a), targets, job.chunks, job.paths);
    std::printf("assembled %s\n", out_path(a).string().c_str());
  });
}

}  // namespace wc::app
