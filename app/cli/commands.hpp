// Subcommands of the dem2d executable; each returns the process exit code.
#pragma once
#include <string>
#include <vector>

namespace CLI { class App; }

namespace dem2d::cli {

void add_run(CLI::App& app);
void add_verify(CLI::App& app);
void add_bench(CLI::App& app);
void add_prepare(CLI::App& app);
void add_plot(CLI::App& app);
void add_reproduce(CLI::App& app);
void add_audit(CLI::App& app);
void add_calibrate(CLI::App& app);

}  // namespace dem2d::cli
