// watercast sfs: not built yet, so it registers nothing ("register a verb only when it works").
#include "apps/verbs.h"

namespace wc::app {

void register_sfs(CLI::App&) {}

}  // namespace wc::app
