#include "node/shutdown.hpp"
#include "solver_node/checkpoint.hpp"
#include "solver_node/solver_node.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

namespace {
// The config of a resumed run: the checkpoint's, plus --set overrides of
// output.* keys only (anything else would make it a different run).
sph::Config resume_config(const solver::Checkpoint& c, const std::string& dir,
                          const std::vector<std::string>& overrides) {
  const std::string source = solver::checkpoint_file(dir);
  YAML::Node root;
  try {
    root = YAML::Load(c.config_yaml);
  } catch (const YAML::Exception& e) {
    throw sph::ConfigError(source + ": malformed config in the checkpoint: " + e.msg);
  }
  std::set<std::string> keys;
  for (const auto& o : overrides) {
    if (o.rfind("output.", 0) != 0)
      throw sph::ConfigError("--set " + o.substr(0, o.find('=')) +
                             ": with --resume only output.* keys may be set (the rest comes from " + source + ")");
    keys.insert(sph::apply_override(root, o));
  }
  return sph::Config::from_yaml(root, source, &keys);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphlcm solver_node: runs an SPH case and publishes it over LCM"};
  std::string config_path, resume_dir;
  std::vector<std::string> overrides;
  solver::SolverOptions options;
  app.add_option("--config", config_path, "case file (YAML); required unless --resume");
  app.add_option("--set", overrides, "override a config key, dotted.key=value (repeatable)");
  app.add_option("--summary-json", options.summary_json, "write the run's summary here");
  app.add_option("--profile-csv", options.profile_csv, "write the final binned profile (channel cases)");
  app.add_option("--checkpoint-dir", options.checkpoint_dir,
                 "write DIR/checkpoint.bin every output.checkpoint_every steps (default with --resume: its DIR)");
  app.add_option("--resume", resume_dir, "continue the run checkpointed in DIR/checkpoint.bin (config from there)");
  app.add_flag("!--no-progress", options.progress, "no progress lines on stderr");
  node::add_common_options(app, options.node);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code() == 0 ? app.exit(e) : (app.exit(e), solver::kBadConfig);
  }
  if (config_path.empty() == resume_dir.empty()) {
    std::fprintf(stderr, "solver_node: %s\n",
                 resume_dir.empty() ? "--config FILE is required (or --resume DIR)"
                                    : "--resume DIR takes the config from the checkpoint; drop --config");
    return solver::kBadConfig;
  }
  node::install_stop_handlers();
  try {
    std::optional<solver::Checkpoint> checkpoint;
    std::optional<sph::Config> config;
    if (!resume_dir.empty()) {
      try {
        checkpoint = solver::read_checkpoint(resume_dir);
      } catch (const solver::CheckpointError& e) {
        std::fprintf(stderr, "solver_node: --resume: %s\n", e.what());
        return solver::kBadConfig;
      }
      config = resume_config(*checkpoint, resume_dir, overrides);
      if (options.checkpoint_dir.empty()) options.checkpoint_dir = resume_dir;
    } else {
      config = sph::Config::load(config_path, overrides);
    }
    // Building the case checks what needs the geometry (time.dt against
    // the stability limit); name the source like the config's own checks.
    std::optional<solver::SolverNode> solver;
    try {
      solver.emplace(*config, options);
    } catch (const sph::ConfigError& e) {
      std::string source = resume_dir.empty() ? config_path : solver::checkpoint_file(resume_dir);
      for (const auto& o : overrides)
        if (o.rfind("time.dt=", 0) == 0) source = "--set time.dt";
      const std::string what = e.what();
      throw sph::ConfigError(what.rfind("time.dt", 0) == 0 && source == "--set time.dt"
                                 ? "--set " + what
                                 : source + ": " + what);
    }
    // Only now, with the config known good, touch the disk.
    if (!options.checkpoint_dir.empty()) solver::prepare_checkpoint_dir(options.checkpoint_dir);
    if (checkpoint) solver->restore(*checkpoint);
    return solver->run();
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
