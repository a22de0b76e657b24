// solver_node: runs one SPH case and publishes run info, chunked particle
// state and diagnostics over LCM; writes a summary JSON at the end.
#pragma once

#include "node/exit_codes.hpp"
#include "node/runtime.hpp"
#include "solver_node/checkpoint.hpp"
#include "sph/config.hpp"
#include "sph/simulation.hpp"

#include "sph/lattice_flow.hpp"

#include <sphlcm/diagnostics_t.hpp>
#include <sphlcm/lattice_flow_t.hpp>
#include <sphlcm/run_info_t.hpp>
#include <sphlcm/state_chunk_t.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

namespace solver {

// Exit codes of solver_node.

struct SolverOptions {
  node::NodeOptions node;
  std::string summary_json;  // where to write the summary; empty: nowhere
  std::string profile_csv;   // where to write the final binned profile; empty: nowhere
  bool progress = true;      // progress lines on stderr
  // Folder for restart checkpoints (every output.checkpoint_every steps);
  // empty: none. Checked with prepare_checkpoint_dir() by the caller.
  std::string checkpoint_dir;
};

class SolverNode {
 public:
  // Throws schema::KeyError for a config the case builder rejects.
  SolverNode(const sph::Config& config, SolverOptions options);

  // Continues the run saved in `c` (same run id, step, time and state);
  // call before run(). Throws std::invalid_argument if it does not fit the config.
  void restore(const Checkpoint& c);
  // The current state as a checkpoint.
  Checkpoint checkpoint() const;
  long checkpoints_written() const { return checkpoints_written_; }
  long checkpoint_failures() const { return checkpoint_failures_; }

  // Runs to t_end (or a stop request, or divergence); returns the exit code.
  int run();

  const sph::Simulation& simulation() const { return sim_; }
  int64_t run_id() const { return run_id_; }
  // The summary of the run so far, as written to --summary-json.
  nlohmann::json summary(const std::string& status) const;

 private:
  void publish_run_info();
  void publish_state();
  void publish_diagnostics(const sph::Diagnostics& d);
  void publish_lattice_flow();
  void print_progress(bool force);
  bool diverged(const sph::Diagnostics& d) const;
  void write_summary(const std::string& status) const;
  void write_profile() const;
  void save_checkpoint();
  double wall_seconds() const;

  SolverOptions options_;
  sph::Simulation sim_;
  node::NodeRuntime runtime_;
  int64_t run_id_;
  int64_t start_utime_;
  std::string config_yaml_;
  std::chrono::steady_clock::time_point start_, last_info_, last_progress_;
  // Rate over the steps since the last diagnostics message.
  std::chrono::steady_clock::time_point rate_mark_;
  long rate_mark_step_ = 0;
  double step_wall_ = 0, particle_steps_per_s_ = 0;
  sphlcm::state_chunk_t chunk_;  // reused: no allocation per snapshot
  long checkpoints_written_ = 0, checkpoint_failures_ = 0;
  sph::SteadyStateIndicator steady_;  // superficial velocity history (lattice_flow_t)
  sph::History history_;               // the case's scalars at each diagnostics step
};

}  // namespace solver
