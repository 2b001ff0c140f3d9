// watercast view: not built yet, so it registers nothing ("register a verb only when it works").
#include "apps/verbs.h"

namespace wc::app {

void register_view(CLI::App&) {}

}  // namespace wc::app
