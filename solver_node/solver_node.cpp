#include "solver_node/solver_node.hpp"

#include "node/safe_file.hpp"
#include "schema/limits.hpp"
#include "node/shutdown.hpp"

#include <sphlcm/version.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <random>
#include <unistd.h>

namespace solver {

namespace {
using Clock = std::chrono::steady_clock;

int64_t make_run_id() {
  std::random_device rd;
  const uint64_t r = (static_cast<uint64_t>(rd()) << 32) ^ rd() ^ static_cast<uint64_t>(getpid());
  return static_cast<int64_t>(r & 0x7fffffffffffffffULL);
}

std::string format_duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 120) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
  return buf;
}
}  // namespace

SolverNode::SolverNode(const sph::Config& config, SolverOptions options)
    : options_(std::move(options)),
      sim_(config),
      runtime_("solver_node", options_.node),
      run_id_(make_run_id()),
      start_utime_(node::now_utime()),
      config_yaml_(sim_.config().to_yaml()) {
  // A t_end of many lifetimes is a typo, not a run: counted with the dt in
  // force at t = 0 (sph/config.cpp bounds a fixed time.dt alike).
  const double steps = sim_.config().time.t_end / sim_.next_dt();
  if (!(steps <= sph::kMaxSteps))
    throw schema::KeyError("time.t_end", schema::round_figure(sim_.config().time.t_end) + " s is about " +
                                             schema::round_figure(steps) + " steps; at most " +
                                             schema::round_figure(sph::kMaxSteps));
  runtime_.set_run_id(run_id_);
  const int chunk = sim_.config().output.chunk_particles;
  chunk_.run_id = run_id_;
  for (auto* v : {&chunk_.x, &chunk_.y, &chunk_.u, &chunk_.v, &chunk_.rho, &chunk_.p}) v->reserve(chunk);
  chunk_.kind.reserve(chunk);
}

void SolverNode::restore(const Checkpoint& c) {
  if (c.fluid != sim_.particles().fluid)
    throw std::invalid_argument("checkpoint holds " + std::to_string(c.fluid) +
                                " fluid particles, the case builds " + std::to_string(sim_.particles().fluid));
  sim_.restore(c.state);
  run_id_ = c.run_id;
  start_utime_ = c.start_utime;
  chunk_.run_id = run_id_;
  runtime_.set_run_id(run_id_);
}

Checkpoint SolverNode::checkpoint() const {
  Checkpoint c;
  c.run_id = run_id_;
  c.start_utime = start_utime_;
  c.fluid = sim_.particles().fluid;
  c.config_yaml = config_yaml_;
  c.state = sim_.restart_state();
  return c;
}

void SolverNode::save_checkpoint() {
  try {
    write_checkpoint(options_.checkpoint_dir, checkpoint());
    ++checkpoints_written_;
  } catch (const CheckpointError& e) {  // a full disk must not end the run
    ++checkpoint_failures_;
    std::fprintf(stderr, "solver_node: warning: checkpoint at step %ld not written (%s); keeping the previous one\n",
                 sim_.step(), e.what());
  }
}

double SolverNode::wall_seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void SolverNode::publish_run_info() {
  sphlcm::run_info_t info;
  info.utime = node::now_utime();
  info.run_id = run_id_;
  info.start_utime = start_utime_;
  info.case_name = sph::to_string(sim_.config().case_kind);
  info.pressure_gradient = sph::to_string(sim_.config().sph.pressure_gradient);
  info.config_yaml = config_yaml_;
  info.version = sphlcm::kVersion;
  info.particles = sim_.particles().size();
  info.fluid_particles = sim_.particles().fluid;
  runtime_.lcm().publish(runtime_.channel(node::channel::kRunInfo), &info);
  last_info_ = Clock::now();
}

void SolverNode::publish_state() {
  const sph::Particles& P = sim_.particles();
  const int n = P.size(), per = sim_.config().output.chunk_particles;
  const int count = (n + per - 1) / per;
  chunk_.utime = node::now_utime();
  chunk_.step = sim_.step();
  chunk_.t = sim_.time();
  chunk_.chunk_count = count;
  chunk_.total_particles = n;
  const std::string ch = runtime_.channel(node::channel::kState);
  for (int c = 0; c < count; ++c) {
    const int lo = c * per, k = std::min(per, n - lo);
    chunk_.chunk_index = c;
    chunk_.particle_offset = lo;
    chunk_.n = k;
    chunk_.kind.resize(k);
    for (int i = 0; i < k; ++i) chunk_.kind[i] = static_cast<int8_t>(P.kind(lo + i));
    auto copy = [&](std::vector<double>& dst, const Eigen::ArrayXd& src) {
      dst.assign(src.data() + lo, src.data() + lo + k);
    };
    copy(chunk_.x, P.x);
    copy(chunk_.y, P.y);
    copy(chunk_.u, P.u);
    copy(chunk_.v, P.v);
    copy(chunk_.rho, P.rho);
    copy(chunk_.p, P.p);
    runtime_.lcm().publish(ch, &chunk_);
  }
}

void SolverNode::publish_diagnostics(const sph::Diagnostics& d) {
  const auto now = Clock::now();
  const long steps = sim_.step() - rate_mark_step_;
  if (steps > 0) {
    const double wall = std::chrono::duration<double>(now - rate_mark_).count();
    step_wall_ = wall / steps;
    particle_steps_per_s_ = wall > 0 ? steps * double(sim_.particles().size()) / wall : 0.0;
  }
  rate_mark_ = now;
  rate_mark_step_ = sim_.step();

  sphlcm::diagnostics_t m;
  m.utime = node::now_utime();
  m.run_id = run_id_;
  m.step = sim_.step();
  m.t = sim_.time();
  m.t_end = sim_.config().time.t_end;
  m.dt = sim_.last_dt();
  m.kinetic_energy = d.kinetic_energy;
  m.max_speed = d.max_speed;
  m.rho_min = d.rho_min;
  m.rho_max = d.rho_max;
  m.max_density_variation = d.max_density_variation;
  m.residual_mean = d.residual_mean;
  m.residual_max = d.residual_max;
  m.wall_time_per_step = step_wall_;
  m.particle_steps_per_s = particle_steps_per_s_;
  history_.add(sim_.time(), sim_.measure().scalars);
  // Lattice quantities go first: a step's diagnostics message is its last.
  // (lattice_flow_t predates the case unit; other cases publish no extra message.)
  if (sim_.config().case_kind == sph::CaseKind::CylinderLattice) publish_lattice_flow();
  runtime_.lcm().publish(runtime_.channel(node::channel::kDiagnostics), &m);
}

void SolverNode::publish_lattice_flow() {
  const sph::Config& c = sim_.config();
  const sph::LatticeFlow f = sph::lattice_flow(sim_.particles(), c);
  steady_.add(sim_.time(), f.superficial_velocity);
  const double dx = sim_.setup().dx;
  const auto mid = sph::line_profile(sim_.particles(), c, 0.5 * c.geometry.cell, dx);
  const auto edge = sph::line_profile(sim_.particles(), c, c.geometry.cell, dx);
  sphlcm::lattice_flow_t m;
  m.utime = node::now_utime();
  m.run_id = run_id_;
  m.step = sim_.step();
  m.t = sim_.time();
  m.superficial_velocity = f.superficial_velocity;
  m.mean_fluid_velocity = f.mean_fluid_velocity;
  m.drag_per_length = f.drag_per_length;
  m.body_force_per_length = f.body_force_per_length;
  m.permeability = f.permeability;
  m.drag_coefficient = f.drag_coefficient;
  m.steady_state_change = steady_.relative_change();
  m.nbins = static_cast<int32_t>(mid.y.size());
  m.y = mid.y;
  m.u_mid = mid.u;
  m.u_edge = edge.u;
  runtime_.lcm().publish(runtime_.channel(node::channel::kLatticeFlow), &m);
}

void SolverNode::print_progress(bool force) {
  if (!options_.progress) return;
  const auto now = Clock::now();
  if (!force && std::chrono::duration<double>(now - last_progress_).count() <
                    sim_.config().output.progress_period)
    return;
  last_progress_ = now;
  const double t = sim_.time(), t_end = sim_.config().time.t_end, wall = wall_seconds();
  const double eta = t > 0 ? wall * (t_end - t) / t : NAN;
  std::fprintf(stderr, "solver_node: step %ld  t %.4g / %.4g s (%.0f%%)  wall %s  ETA %s\n",
               sim_.step(), t, t_end, 100.0 * t / t_end, format_duration(wall).c_str(),
               format_duration(eta).c_str());
}

bool SolverNode::diverged(const sph::Diagnostics& d) const {
  return !d.finite || d.max_density_variation > sim_.config().limits.max_density_variation;
}

nlohmann::json SolverNode::summary(const std::string& status) const {
  const sph::Config& c = sim_.config();
  const double wall = wall_seconds();
  const sph::Diagnostics d = sim_.diagnostics();
  nlohmann::json j;
  j["status"] = status;
  j["run_id"] = run_id_;
  j["case"] = sph::to_string(c.case_kind);
  j["formulation"] = sph::to_string(c.sph.pressure_gradient);
  j["kernel"] = sph::to_string(c.sph.kernel);
  j["wall"] = sph::to_string(c.sph.wall);
  j["density"] = sph::to_string(c.sph.density);
  j["integrator"] = sph::to_string(c.time.integrator);
  j["viscous"] = sph::to_string(c.time.viscous);
  j["regularisation"] = sph::to_string(c.sph.regularisation);
  if (c.time.viscous == sph::ViscousKind::Implicit) {
    const sph::ViscousStats& v = sim_.viscous_stats();
    j["viscous_cg_iterations_mean"] = v.mean_iterations();
    j["viscous_cg_iterations_max"] = v.max_iterations;
    j["viscous_cg_residual_max"] = v.max_residual;
  }
  j["lattice"] = sph::to_string(c.geometry.lattice);
  j["sound_speed"] = sim_.sound_speed();
  j["h_over_dx"] = c.sph.h_over_dx;
  j["particles_across"] = c.geometry.particles_across;
  j["particles"] = sim_.particles().size();
  j["fluid_particles"] = sim_.particles().fluid;
  j["steps"] = sim_.step();
  j["t"] = sim_.time();
  j["t_end"] = c.time.t_end;
  j["wall_s"] = wall;
  j["particle_steps_per_s"] = wall > 0 ? sim_.step() * double(sim_.particles().size()) / wall : 0.0;
  j["max_density_variation"] = d.max_density_variation;
  j["residual_mean"] = d.residual_mean;
  j["residual_max"] = d.residual_max;
  if (!options_.checkpoint_dir.empty()) {
    j["checkpoints_written"] = checkpoints_written_;
    j["checkpoint_failures"] = checkpoint_failures_;
  }
  const sph::Measures measures = sim_.measure();
  for (const auto& [name, value] : measures.scalars) j[name] = value;
  sph::Scalars run_scalars;
  sim_.case_unit().summarise(c, history_, run_scalars);
  for (const auto& [name, value] : run_scalars) j[name] = value;
  if (measures.profile && measures.has_exact) {
    const auto e = sph::profile_errors(*measures.profile);
    j["l2_rel"] = e.l2_rel;
    j["linf_rel"] = e.linf_rel;
    j["profile_bins"] = e.bins;
  }
  return j;
}

void SolverNode::write_summary(const std::string& status) const {
  if (options_.summary_json.empty()) return;
  node::write_file_atomically(options_.summary_json, summary(status).dump(2) + "\n");
}

void SolverNode::write_profile() const {
  if (options_.profile_csv.empty()) return;
  const auto profile = sim_.measure().profile;
  if (!profile) return;
  std::ostringstream out;
  out.precision(17);
  out << "y_m,u_m_per_s,u_exact_m_per_s,particles\n";
  for (size_t b = 0; b < profile->y.size(); ++b)
    out << profile->y[b] << ',' << profile->u[b] << ',' << profile->u_exact[b] << ',' << profile->count[b] << '\n';
  node::write_file_atomically(options_.profile_csv, out.str());
}

int SolverNode::run() {
  const sph::OutputConfig& out = sim_.config().output;
  start_ = rate_mark_ = last_progress_ = Clock::now();
  runtime_.set_state(sphlcm::heartbeat_t::RUNNING, "stepping");
  publish_run_info();
  publish_state();
  publish_diagnostics(sim_.diagnostics());

  int code = node::kExitOk;
  std::string status = "ok";
  while (!sim_.finished()) {
    if (node::stop_requested()) {
      code = node::kExitInterrupted;
      status = "interrupted";
      break;
    }
    try {
      sim_.advance();
    } catch (const sph::ViscousSolveError& e) {  // as a divergence: keep the state, write the summary
      code = node::kExitDiverged;
      status = "viscous_solve_failed";
      std::fprintf(stderr, "solver_node: %s\n", e.what());
      break;
    }
    const sph::Diagnostics d = sim_.diagnostics();
    const bool last = sim_.finished();
    if (diverged(d)) {
      code = node::kExitDiverged;
      status = "diverged";
      std::fprintf(stderr, "solver_node: diverged at step %ld, t = %g s (max |rho-rho0|/rho0 = %g)\n",
                   sim_.step(), sim_.time(), d.max_density_variation);
      break;
    }
    if (!options_.checkpoint_dir.empty() && sim_.at_checkpoint_step()) save_checkpoint();
    if (last || sim_.step() % out.state_every == 0) publish_state();
    if (last || sim_.step() % out.diagnostics_every == 0) publish_diagnostics(d);
    if (std::chrono::duration<double>(Clock::now() - last_info_).count() >= out.run_info_period)
      publish_run_info();
    runtime_.tick();
    print_progress(false);
  }
  if (code != node::kExitOk) {  // keep the state where it stopped
    publish_state();
    publish_diagnostics(sim_.diagnostics());
  }
  publish_run_info();
  print_progress(true);
  write_summary(status);
  write_profile();
  runtime_.set_state(code == node::kExitOk ? sphlcm::heartbeat_t::DONE : sphlcm::heartbeat_t::ERROR, status);
  return code;
}

}  // namespace solver
