// Each verb of the command line lives in its own file and registers itself here.
#pragma once
#include <CLI/CLI.hpp>

namespace wc::app {

void register_info(CLI::App& app);
void register_sfs(CLI::App& app);
void register_flow(CLI::App& app);
void register_recon(CLI::App& app);
void register_view(CLI::App& app);
void register_author(CLI::App& app);
void register_render(CLI::App& app);
void register_export(CLI::App& app);
void register_farm(CLI::App& app);

}  // namespace wc::app
