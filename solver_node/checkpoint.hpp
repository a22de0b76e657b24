// Restart checkpoints of solver_node: the full integrator state of a run in
// one binary file, DIR/checkpoint.bin, written to DIR/checkpoint.bin.tmp,
// fsynced, renamed over the previous one and the folder fsynced, so a crash
// or a full disk leaves either the old checkpoint or the new one, never half.
//
// Layout (native byte order, little-endian on the x86-64/arm64 we build for;
// a checkpoint is for resuming on the same kind of machine):
//   char[8]  magic "SPHCKPT1"
//   uint32   format version (2)
//   uint32   byte-order mark 0x01020304
//   int64    run_id, start_utime, step
//   double   t, last_dt, max_acceleration
//   int32    particles n, fluid particles
//   uint64   length of the config text, then the text (resolved config YAML)
//   double   x[n], y[n], u[n], v[n], rho[n], m[n]
//   uint64   FNV-1a 64 of every byte before it
// The derived fields (pressure, accelerations, density rate, wall velocities)
// are recomputed from these by one evaluation; max_acceleration, which sets
// the next step's limit, is kept because the leapfrog evaluates at half steps.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace solver {

struct Checkpoint {
  int64_t run_id = 0;
  int64_t start_utime = 0;
  int64_t step = 0;
  double t = 0, last_dt = 0;
  double max_acceleration = 0;  // of the last evaluation [m/s^2]
  int32_t fluid = 0;
  std::string config_yaml;  // resolved config of the run
  Eigen::ArrayXd x, y, u, v, rho, m;
};

// A missing, unreadable, truncated or corrupt checkpoint; the message names the file.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string checkpoint_file(const std::string& dir);

// Checks at start that checkpoints can be written into `dir` (creating it if
// absent). Throws std::invalid_argument naming the path otherwise.
void prepare_checkpoint_dir(const std::string& dir);

// Writes atomically (see above). Throws CheckpointError; the previous
// checkpoint is then untouched.
void write_checkpoint(const std::string& dir, const Checkpoint& c);

// Reads and verifies DIR/checkpoint.bin. Throws CheckpointError.
Checkpoint read_checkpoint(const std::string& dir);

}  // namespace solver
