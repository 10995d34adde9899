// dem2d: a verification-first 2D DEM solver for dry granular soils.
#include "cli/commands.hpp"
#include "core/build_info.hpp"
#include "core/types.hpp"
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>

int main(int argc, char** argv) {
  CLI::App app{"dem2d: 2D discrete element solver for dry granular soils (disks, stick-slip friction, "
               "rolling resistance), verification-first.\nSI units throughout."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(dem2d::build_version()) + " (" + dem2d::build_commit() + ")");
  dem2d::cli::add_run(app);
  dem2d::cli::add_verify(app);
  dem2d::cli::add_bench(app);
  dem2d::cli::add_prepare(app);
  dem2d::cli::add_plot(app);
  dem2d::cli::add_reproduce(app);
  dem2d::cli::add_audit(app);
  dem2d::cli::add_calibrate(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; any other parse error is a usage error (2)
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const dem2d::InputError& e) {
    fmt::print(stderr, "dem2d: error: {}\n", e.what());
    return 2;
  } catch (const dem2d::InstabilityError& e) {
    fmt::print(stderr, "\ndem2d: stopped: {}\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "dem2d: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
