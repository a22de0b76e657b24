// Checkpoint and restart, in process over memq://: a run resumed from a
// checkpoint ends bit-identical to the uninterrupted run; a checkpoint that
// cannot be written leaves the previous one and the run goes on; a corrupt
// checkpoint is refused.
#include "solver_node/checkpoint.hpp"
#include "solver_node/solver_node.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <sys/resource.h>

#include "node/shutdown.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("sphlcm_ckpt_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

solver::SolverOptions options(const std::string& checkpoint_dir) {
  solver::SolverOptions o;
  o.node.shared_lcm = std::make_shared<lcm::LCM>("memq://");
  o.progress = false;
  o.checkpoint_dir = checkpoint_dir;
  return o;
}

struct Case {
  const char* name;
  const char* file;
  std::vector<std::string> overrides;
};
// Names the ctest entries by the case, not by the struct's bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

sph::Config config_of(const Case& c) {
  return sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + c.file, c.overrides);
}

void expect_identical(const sph::Particles& a, const sph::Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  const std::pair<const char*, const Eigen::ArrayXd sph::Particles::*> fields[] = {
      {"x", &sph::Particles::x},   {"y", &sph::Particles::y},       {"u", &sph::Particles::u},
      {"v", &sph::Particles::v},   {"rho", &sph::Particles::rho},   {"m", &sph::Particles::m},
      {"p", &sph::Particles::p},   {"ax", &sph::Particles::ax},     {"ay", &sph::Particles::ay},
      {"drho", &sph::Particles::drho}};
  for (const auto& [name, f] : fields) {
    const Eigen::ArrayXd &x = a.*f, &y = b.*f;
    long differ = 0;
    for (Eigen::Index i = 0; i < x.size(); ++i) differ += !(x[i] == y[i]);  // exact, bit for bit
    EXPECT_EQ(differ, 0) << name << ": " << differ << " of " << x.size() << " values differ";
  }
}

class Resume : public testing::TestWithParam<Case> {};

TEST_P(Resume, ResumedRunIsBitIdenticalToTheUninterruptedOne) {
  const Case& c = GetParam();
  const sph::Config config = config_of(c);
  const std::string dir_a = fresh_dir(std::string(c.name) + "_a");

  // Uninterrupted run, checkpointing every K steps.
  solver::SolverNode full(config, options(dir_a));
  ASSERT_EQ(full.run(), node::kExitOk);
  const long steps = full.simulation().step();
  const long k = config.output.checkpoint_every;
  ASSERT_GE(steps, 2 * k + 1) << "the case must pass at least two checkpoints";
  EXPECT_EQ(full.checkpoints_written(), steps / k);
  EXPECT_EQ(full.checkpoint_failures(), 0);
  // Builds besides the skin's own: the first (the setup's reorder, when on),
  // one a checkpoint, one each later reorder.
  const long forced = std::max(1L, full.simulation().reorders()) + steps / k;
  EXPECT_GT(full.simulation().neighbor_list_builds(), forced)
      << "particles must cross the skin for the test to mean anything";

  // An interrupted run: stopped after its first checkpoint, as a kill would.
  const std::string dir_b = fresh_dir(std::string(c.name) + "_b");
  {
    sph::Config short_run = config;
    solver::SolverNode first(short_run, options(dir_b));
    // Stop request once the first checkpoint is on disk: polled every step.
    struct stat st;
    std::thread watcher([&] {
      while (stat(solver::checkpoint_file(dir_b).c_str(), &st) != 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
      node::request_stop();
    });
    const int code = first.run();
    watcher.join();
    node::clear_stop();
    EXPECT_TRUE(code == node::kExitInterrupted || code == node::kExitOk);
  }
  const solver::Checkpoint ck = solver::read_checkpoint(dir_b);
  EXPECT_EQ(ck.state.step % k, 0);
  EXPECT_GT(ck.state.step, 0);

  // Resume from it with the checkpoint's own config, as --resume does.
  const sph::Config resumed_config = sph::Config::from_text(ck.config_yaml, "checkpoint");
  solver::SolverNode resumed(resumed_config, options(dir_b));
  resumed.restore(ck);
  EXPECT_EQ(resumed.run_id(), ck.run_id);
  EXPECT_EQ(resumed.simulation().step(), ck.state.step);
  ASSERT_EQ(resumed.run(), node::kExitOk);
  EXPECT_EQ(resumed.simulation().step(), steps);
  EXPECT_EQ(resumed.simulation().time(), full.simulation().time());
  expect_identical(full.simulation().particles(), resumed.simulation().particles());
  fs::remove_all(dir_a);
  fs::remove_all(dir_b);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, Resume,
    // Fast enough that particles move past the Verlet skin between
    // checkpoints: the uninterrupted runs rebuild their lists on their own
    // too, so the test sees whether the checkpoint step's forced rebuild
    // keeps the summation order in step with the resumed run.
    testing::Values(
        Case{"poiseuille", "poiseuille.yaml",
             {"geometry.particles_across=10", "forcing.body_force=1", "time.t_end=0.012",
              "output.checkpoint_every=100"}},
        Case{"couette_continuity_morris", "couette.yaml",
             {"geometry.particles_across=10", "forcing.wall_velocity=1e-2", "time.t_end=0.015",
              "output.checkpoint_every=9", "sph.density=continuity", "sph.wall=morris", "sph.reorder_every=7",
              "sph.pressure_gradient=symmetric"}},
        Case{"poiseuille_wendland_hex_fixed_dt", "poiseuille.yaml",
             {"geometry.particles_across=8", "geometry.lattice=hexagonal", "sph.kernel=wendland_c2",
              "forcing.body_force=1", "time.t_end=0.01", "time.dt=2e-5", "output.checkpoint_every=150"}},
        // The leapfrog evaluates at half steps: the resumed run must take the
        // saved largest acceleration for its first adaptive step.
        Case{"poiseuille_leapfrog", "poiseuille.yaml",
             {"geometry.particles_across=10", "forcing.body_force=1", "time.t_end=0.012",
              "output.checkpoint_every=100", "time.integrator=leapfrog"}},
        Case{"couette_leapfrog_continuity", "couette.yaml",
             {"geometry.particles_across=10", "forcing.wall_velocity=1e-2", "time.t_end=0.015",
              "output.checkpoint_every=9", "sph.density=continuity", "time.integrator=leapfrog"}},
        // The implicit viscous step lags its viscous acceleration a step (the
        // midpoint predictor's, and the next solve's first guess): saved.
        Case{"poiseuille_implicit", "poiseuille.yaml",
             {"geometry.particles_across=10", "forcing.body_force=1", "time.t_end=0.03",
              "output.checkpoint_every=300", "time.viscous=implicit"}},
        Case{"poiseuille_implicit_leapfrog", "poiseuille.yaml",
             {"geometry.particles_across=10", "forcing.body_force=1", "time.t_end=0.03",
              "output.checkpoint_every=300", "time.viscous=implicit", "time.integrator=leapfrog"}},
        // The adaptive skin depends on the run's history: saved.
        Case{"poiseuille_adaptive_skin", "poiseuille.yaml",
             {"geometry.particles_across=10", "forcing.body_force=1", "time.t_end=0.012",
              "output.checkpoint_every=100", "sph.skin=adaptive"}},
        // The transport velocity's offset is derived from the state and the
        // step's dt (sph/transport_velocity.hpp): the checkpoint needs no more.
        Case{"taylor_green_transport_velocity", "taylor_green.yaml",
             {"geometry.particles_across=20", "initial.perturbation=0.1", "time.t_end=0.2",
              "output.checkpoint_every=30", "sph.eos=relative", "sph.regularisation=transport_velocity"}}),
    [](const testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

solver::Checkpoint small_checkpoint(double x0) {
  solver::Checkpoint c;
  c.run_id = 42;
  c.state.step = 7;
  c.state.t = 0.5;
  c.state.last_dt = 1e-3;
  c.state.max_acceleration = 2.5;
  c.state.skin = 3e-4;
  c.fluid = 2;
  c.config_yaml = "case: poiseuille\n";
  for (auto* a : {&c.state.x, &c.state.y, &c.state.u, &c.state.v, &c.state.rho, &c.state.m}) a->setConstant(3, x0);
  c.state.visc_ax.setConstant(3, -x0);
  c.state.visc_ay.setConstant(3, 2 * x0);
  return c;
}

TEST(Checkpoint, RoundTripsEveryField) {
  const std::string dir = fresh_dir("roundtrip");
  solver::write_checkpoint(dir, small_checkpoint(1.25));
  const solver::Checkpoint c = solver::read_checkpoint(dir);
  EXPECT_EQ(c.run_id, 42);
  EXPECT_EQ(c.state.step, 7);
  EXPECT_EQ(c.state.t, 0.5);
  EXPECT_EQ(c.state.last_dt, 1e-3);
  EXPECT_EQ(c.state.max_acceleration, 2.5);
  EXPECT_EQ(c.state.skin, 3e-4);
  EXPECT_EQ(c.fluid, 2);
  EXPECT_EQ(c.config_yaml, "case: poiseuille\n");
  EXPECT_EQ(c.state.m.size(), 3);
  EXPECT_EQ(c.state.m[2], 1.25);
  ASSERT_EQ(c.state.visc_ax.size(), 3);
  EXPECT_EQ(c.state.visc_ax[1], -1.25);
  EXPECT_EQ(c.state.visc_ay[2], 2.5);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temporary left
  fs::remove_all(dir);
}

// Writes fail past `bytes` in this process (EFBIG, as on a full disk; root
// too, unlike a read-only folder) while it lives.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    std::signal(SIGXFSZ, SIG_IGN);  // as node::install_stop_handlers does
    getrlimit(RLIMIT_FSIZE, &old_);
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &old_); }

 private:
  rlimit old_{};
};

TEST(Checkpoint, FailedWriteKeepsThePreviousCheckpoint) {
  const std::string dir = fresh_dir("failed_write");
  solver::write_checkpoint(dir, small_checkpoint(1.0));
  {
    const FileSizeLimit full(64);
    EXPECT_THROW(solver::write_checkpoint(dir, small_checkpoint(2.0)), solver::CheckpointError);
  }
  EXPECT_EQ(solver::read_checkpoint(dir).state.x[0], 1.0);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temporary left
  fs::remove_all(dir);
}

TEST(Checkpoint, SolverWarnsAndGoesOnWhenCheckpointsCannotBeWritten) {
  const std::string dir = fresh_dir("solver_write_fails");
  const sph::Config config = config_of(
      {"", "poiseuille.yaml", {"geometry.particles_across=8", "time.t_end=0.03", "output.checkpoint_every=3"}});
  solver::SolverNode node(config, options(dir));
  testing::internal::CaptureStderr();
  {
    const FileSizeLimit full(4096);  // a checkpoint of 8 across is ~13 KB
    EXPECT_EQ(node.run(), node::kExitOk);
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(node.checkpoints_written(), 0);
  EXPECT_GT(node.checkpoint_failures(), 0);
  EXPECT_NE(err.find("warning: checkpoint at step 3 not written"), std::string::npos) << err;
  EXPECT_EQ(node.summary("ok")["checkpoint_failures"], node.checkpoint_failures());
  fs::remove_all(dir);
}

TEST(Checkpoint, CorruptOrTruncatedCheckpointsAreRefused) {
  const std::string dir = fresh_dir("corrupt");
  solver::write_checkpoint(dir, small_checkpoint(1.0));
  const std::string path = solver::checkpoint_file(dir);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto rewrite = [&](const std::string& b) { std::ofstream(path, std::ios::binary | std::ios::trunc) << b; };
  std::string flipped = bytes;
  flipped[60] ^= 1;
  rewrite(flipped);
  EXPECT_THROW(solver::read_checkpoint(dir), solver::CheckpointError);
  for (size_t n : {size_t(0), size_t(5), size_t(20), bytes.size() / 2, bytes.size() - 1}) {
    rewrite(bytes.substr(0, n));
    EXPECT_THROW(solver::read_checkpoint(dir), solver::CheckpointError) << n << " bytes";
  }
  rewrite("not a checkpoint at all, just text that is long enough");
  EXPECT_THROW(solver::read_checkpoint(dir), solver::CheckpointError);
  fs::remove(path);
  EXPECT_THROW(solver::read_checkpoint(dir), solver::CheckpointError);
  fs::remove_all(dir);
}

TEST(Checkpoint, RestoreRejectsMismatchedViscousAccelerations) {
  const sph::Config config = config_of({"", "poiseuille.yaml", {"geometry.particles_across=8", "time.viscous=implicit"}});
  sph::Simulation sim(config);
  sph::RestartState s = sim.restart_state();
  ASSERT_EQ(s.visc_ax.size(), sim.particles().size());
  s.visc_ay.resize(0);
  EXPECT_THROW(sim.restore(s), std::invalid_argument);
  s.visc_ay.setZero(s.visc_ax.size());
  EXPECT_NO_THROW(sim.restore(s));
}

TEST(Checkpoint, RestoreRejectsACheckpointOfAnotherCase) {
  const sph::Config config = config_of({"", "poiseuille.yaml", {"geometry.particles_across=8"}});
  solver::SolverNode node(config, options(""));
  EXPECT_THROW(node.restore(small_checkpoint(1.0)), std::invalid_argument);
}

}  // namespace
