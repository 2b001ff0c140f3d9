// Verbs not built yet register nothing ("register a verb only when it works"). Each one's
// file replaces its stub here when it lands.
#include "apps/verbs.h"

namespace wc::app {

void register_sfs(CLI::App&) {}
void register_flow(CLI::App&) {}
void register_recon(CLI::App&) {}
void register_view(CLI::App&) {}
void register_author(CLI::App&) {}

}  // namespace wc::app
