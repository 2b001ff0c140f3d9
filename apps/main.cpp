// watercast: turns videos of real water into 3D water animations (see README.md).
// Exit status: 0 success, 2 usage error, 1 any other failure; errors are one line on stderr
// beginning "watercast: error:" (../shared/docs/interfaces.md).
#include <cstdio>
#include <exception>
#include <string>

#include "apps/verbs.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "export/render_conventions.h"
#include "render/render.h"

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

int fail(const std::string& msg, int code) {
  std::fprintf(stderr, "watercast: error: %s\n", one_line(msg).c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"watercast: 3D water animations from ordinary videos of real water"};
  app.name("watercast");
  app.require_subcommand(1);
  app.fallthrough();
  bool quiet = false;
  int threads = 0;
  app.add_flag("-q,--quiet", quiet, "No progress output");
  app.add_option("--threads", threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024));
  app.parse_complete_callback([&] {
    wc::Progress::set_quiet(quiet);
    if (threads > 0) wc::set_thread_count(threads);
  });

  // export/ carries the renderer's water ambient without linking render/ (docs/architecture.md).
  wc::set_water_ambient_source(&wc::scene_water_ambient);

  wc::app::register_info(app);
  wc::app::register_sfs(app);
  wc::app::register_flow(app);
  wc::app::register_recon(app);
  wc::app::register_view(app);
  wc::app::register_author(app);
  wc::app::register_render(app);
  wc::app::register_export(app);
  wc::app::register_farm(app);

  try {
    // An empty value ("--frames ''", "--truth=") is an error, not the option left out.
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a.size() > 2 && a.rfind("--", 0) == 0 && a.back() == '=')
        throw wc::UsageError(a.substr(0, a.size() - 1) + ": empty value");
      if (a.empty())
        throw wc::UsageError(i > 1 && argv[i - 1][0] == '-'
                                 ? std::string(argv[i - 1]) + ": empty value"
                                 : "argument " + std::to_string(i) + " is empty");
    }
    // The first word that is not an option must be a verb (CLI11 would call it an extra).
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--threads") {
        ++i;
        continue;
      }
      if (!a.empty() && a[0] == '-') continue;
      bool known = false;
      for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        known = known || sub->get_name() == a;
      if (!known) throw wc::UsageError("unknown verb '" + a + "' (watercast --help lists them)");
      break;
    }
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    return fail(e.what(), 2);
  } catch (const wc::Error& e) {
    return fail(e.what(), e.exit_code());
  } catch (const std::bad_alloc&) {
    return fail("out of memory", 1);
  } catch (const std::exception& e) {
    return fail(e.what(), 1);
  }
  return 0;
}
