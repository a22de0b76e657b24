// Restart checkpoints of solver_node: the full integrator state of a run in
// one binary file, DIR/checkpoint.bin, written to DIR/checkpoint.bin.tmp,
// fsynced, renamed over the previous one and the folder fsynced, so a crash
// or a full disk leaves either the old checkpoint or the new one, never half.
//
// Layout (native byte order, little-endian on the x86-64/arm64 we build for;
// a checkpoint is for resuming on the same kind of machine):
//   char[8]  magic "SPHCKPT1"
//   uint32   format version (3)
//   uint32   byte-order mark 0x01020304
//   int64    run_id, start_utime, step
//   double   t, last_dt, max_acceleration, skin
//   int32    particles n, fluid particles
//   uint64   length of the config text, then the text (resolved config YAML)
//   double   x[n], y[n], u[n], v[n], rho[n], m[n]
//   int32    k: n with the implicit viscous step's accelerations, else 0
//   double   visc_ax[k], visc_ay[k]
//   uint64   FNV-1a 64 of every byte before it
// Version 2 (no skin, k, visc_ax, visc_ay) is still read: its runs resume
// with the config's initial skin and no lagged viscous acceleration.
// The other derived fields (pressure, accelerations, density rate, wall
// velocities) are recomputed from these by one evaluation (sph::RestartState
// says why each saved one is needed).
#pragma once

#include "sph/simulation.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace solver {

struct Checkpoint {
  int64_t run_id = 0;
  int64_t start_utime = 0;
  int32_t fluid = 0;
  std::string config_yaml;  // resolved config of the run
  sph::RestartState state;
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
