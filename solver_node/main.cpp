#include "node/shutdown.hpp"
#include "solver_node/solver_node.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"sphlcm solver_node: runs an SPH case and publishes it over LCM"};
  std::string config_path;
  std::vector<std::string> overrides;
  solver::SolverOptions options;
  app.add_option("--config", config_path, "case file (YAML)")->required();
  app.add_option("--set", overrides, "override a config key, dotted.key=value (repeatable)");
  app.add_option("--summary-json", options.summary_json, "write the run's summary here");
  app.add_option("--profile-csv", options.profile_csv, "write the final binned profile (channel cases)");
  app.add_flag("!--no-progress", options.progress, "no progress lines on stderr");
  node::add_common_options(app, options.node);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code() == 0 ? app.exit(e) : (app.exit(e), solver::kBadConfig);
  }
  node::install_stop_handlers();
  try {
    const sph::Config config = sph::Config::load(config_path, overrides);
    solver::SolverNode solver(config, options);
    return solver.run();
  } catch (const sph::ConfigError& e) {
    std::fprintf(stderr, "solver_node: config error: %s\n", e.what());
    return solver::kBadConfig;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "solver_node: %s\n", e.what());
    return solver::kBadConfig;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "solver_node: error: %s\n", e.what());
    return 1;
  }
}
