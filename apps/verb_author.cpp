// watercast author: not built yet, so it registers nothing ("register a verb only when it works").
#include "apps/verbs.h"

namespace wc::app {

void register_author(CLI::App&) {}

}  // namespace wc::app
