// Throughput of the SPH core on the Poiseuille and cylinder-lattice cases at
// several sizes and thread counts. Each row runs in a forked child, so its
// peak memory is its own. Prints a Markdown table:
//   particle-updates/s  = particles (fluid + boundary) x steps / wall time of
//                         the stepping loop (the fastest of five equal
//                         segments of the time budget)
//   pair interactions/s = listed neighbour entries (each pair once per
//                         particle of it) x evaluations per step x steps / time
//   ns / particle / step = 1e9 / particle-updates per second
//   peak bytes / particle = peak resident memory of the row's process up to
//                         the end of the first fifth of the timed steps in
//                         which the run rebuilt its lists, or of the last
//                         (setup included; before the rebuild timing below
//                         adds its own lists) over what it held before
//                         building the run, / particles
//   rebuilds = neighbour-list rebuilds during the timed steps (the lists are
//              rebuilt only once a particle has moved half the skin)
//   rebuilds / step = rebuilds / steps timed
//   skin / support = the skin of the run's lists after the timed steps (with
//                    sph.skin: adaptive, the one its last rebuild chose)
//   one rebuild / step  = time of one forced rebuild of lists at the run's
//                         skin, timed right after each fifth of the timed
//                         steps on its positions, so in the same minutes as
//                         the steps, from the fifth the peak memory is read
//                         in on (the fastest of those; before each rebuild
//                         the positions are written afresh on the threads
//                         the integrator writes them on, as in a run, and
//                         that copy is not timed) / time of one
//                         step without a rebuild (the mean over the timed
//                         steps that did not rebuild, fastest fifth)
//   rebuild share = rebuilds / step x one rebuild / step: the time the run
//                   spends rebuilding, over its time without rebuilds
//   reorder / step      = reorders during the timed steps / steps timed x one
//                         sort of the fluid particles by cell plus the list
//                         rebuild it needs / time of one step (sph.reorder_every,
//                         or sooner when a rebuild finds them out of order)
//   publish / step      = filling and encoding one state snapshot's chunks /
//                         (time of one step x output.state_every)
//   order = fluid particle order in memory: cell (sorted by cell at setup,
//           every sph.reorder_every steps and once a rebuild finds over 5 %
//           of them out of cell order), build (the case's rows,
//           sph.reorder_every=0), random (--shuffle: a random permutation,
//           never sorted; what locality is worth)
//
//   build/bin/sph_bench [--sizes 2e3,1e4,1e5,1e6] [--threads 1,2] [--seconds 3]
//                       [--case NAME] [--shuffle] [--skin adaptive|FRACTION]
//                       [--phases] [--set key=value]...
// --phases prints a table of where the forced rebuilds' time goes (the
// timing of "one rebuild / step"), a row a thread, in us per rebuild: each
// phase of NeighborGrid::build() on that thread (NeighborGrid::BuildPhase;
// "wait" the barrier after the phase before it), summed over the forced
// rebuilds of all five segments / their number; all phases = their sum;
// whole rebuild = the wall time of those rebuilds / their number (the
// phases and what build() does outside its parallel region).
// --skin replays every timed step's positions through a second neighbour grid
// with that skin (NeighborGrid::Skin; the run itself keeps its sph.skin)
// and prints a second table:
//   rebuilds / step = the replay grid's rebuilds / steps timed
//   entries / run's = its list entries over the run's, both averaged over
//                     the timed steps
//   grid time / step = its update() calls (rebuilds included) / steps timed,
//                      over the run's step without a rebuild
//   est. step / run's = (step without rebuild x entries / run's + grid time)
//                       / the run's mean step (rebuilds included): the step
//                       with the replay's skin over the run's, if the step's
//                       work scales with the list entries
// Defaults to PySPH's setting for comparison (h = dx, one force evaluation a
// step): --set sph.h_over_dx=1 --set time.integrator=leapfrog; later --set
// options override these.
#include "solver_node/solver_node.hpp"
#include "sph/parallel.hpp"
#include "sph/simulation.hpp"

#include <omp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

long resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

// The process's peak resident memory so far.
double peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss * 1024.0;
}

std::vector<double> parse_list(const char* text) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  return out;
}

// A config of about `n` particles for the case.
sph::Config sized_config(const std::string& name, double n, std::vector<std::string> overrides) {
  const std::string path = std::string(SPHLCM_SOURCE_DIR) + "/config/" + name + ".yaml";
  if (name == "poiseuille") {
    // Rows across x particles along, walls included: about (across + 10) x along.
    const int across = std::max(10, static_cast<int>(std::sqrt(n)));
    const int along = std::max(16, static_cast<int>(n / (across + 10)));
    overrides.insert(overrides.begin(), {"geometry.particles_across=" + std::to_string(across),
                                         "geometry.particles_along=" + std::to_string(along)});
    return sph::Config::load(path, overrides);
  }
  // Lattice: spacing L / side with side^2 ~ n sites (fluid + boundary).
  const int side = std::max(30, static_cast<int>(std::lround(std::sqrt(n))));
  char spacing[64];
  std::snprintf(spacing, sizeof spacing, "geometry.spacing=%.17g", 0.1 / side);
  overrides.insert(overrides.begin(), spacing);
  return sph::Config::load(path, overrides);
}

// What a child measures; plain data, sent back through a pipe.
struct Row {
  int particles = 0, threads = 0, steps = 0, evaluations = 0;
  long rebuilds = 0;
  double h_over_dx = 0, step_s = 0, quiet_step_s = 0, list_entries = 0, baseline_bytes = 0, peak_bytes = 0;
  // The --skin replay grid: rebuilds, mean entries (and the run's), time.
  long replay_rebuilds = 0;
  double replay_entries = 0, run_entries = 0, replay_s = 0, replay_skin = 0;
  double skin = 0;  // the run's skin after the timed steps [supports]
  double build_s = 0, reorder_s = 0, publish_s = 0;
  int state_every = 0;
  long reorders = 0;  // during the timed steps
  char integrator[16] = {};
  char order[8] = {};
  // --phases: the forced rebuilds' phase times (all segments) and their wall time.
  sph::PhaseTimes phases;
  double forced_s = 0;
};

// What every measurement of a run of sph_bench shares.
struct Options {
  double budget_s = 3.0;
  bool shuffle = false;
  std::optional<sph::NeighborGrid::Skin> replay_skin;
  std::vector<std::string> overrides;
  bool phases = false;
};

// Puts the fluid particles in a random order (through restore(), as a
// checkpoint would load them); the run must not reorder them again.
void shuffle_fluid(sph::Simulation& sim) {
  const sph::Particles& P = sim.particles();
  std::vector<int> perm(P.fluid);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(12345));
  sph::RestartState s = sim.restart_state();
  for (Eigen::ArrayXd* a : {&s.x, &s.y, &s.u, &s.v, &s.rho, &s.m, &s.visc_ax, &s.visc_ay}) {
    if (a->size() == 0) continue;
    const Eigen::ArrayXd from = *a;
    for (int i = 0; i < P.fluid; ++i) (*a)[i] = from[perm[i]];
  }
  sim.restore(s);
}

Row measure(const std::string& name, double n, int threads, const Options& options) {
  const double budget_s = options.budget_s;
  const bool shuffle = options.shuffle;
  const auto& replay_skin = options.replay_skin;
  omp_set_num_threads(threads);
  Row r;
  r.baseline_bytes = static_cast<double>(resident_bytes());
  sph::Config config = sized_config(name, n, options.overrides);
  config.time.t_end = 1e30;  // the budget ends the timed loop, not the case
  if (shuffle) config.sph.reorder_every = 0;
  sph::Simulation sim(config);
  if (shuffle) shuffle_fluid(sim);
  const int N = sim.particles().size();
  sim.advance();  // warm-up: first lists, caches
  const long builds0 = sim.neighbor_list_builds(), reorders0 = sim.reorders();
  const sph::Particles& P = sim.particles();
  std::optional<sph::NeighborGrid> replay;
  if (replay_skin) {
    replay.emplace(sim.setup().box, sim.support(), *replay_skin);
    for (int k = 0; k < 2; ++k) replay->build(P.x, P.y, P.fluid);  // both row buffers sized
  }
  sph::NeighborGrid run_lists(sim.setup().box, sim.support(), sim.neighbor_skin_policy());  // the run's kind, for its entries
  // The budget in five segments; the fastest segment's time per step is
  // reported (this VM's speed drifts by +-15 % over seconds), and its time
  // per step over the steps that did not rebuild.
  int steps = 0;
  r.step_s = r.quiet_step_s = r.build_s = 1e300;
  bool peak_read = false;
  for (int segment = 0; segment < 5; ++segment) {
    int k = 0, quiet = 0;
    double quiet_s = 0, wall_s = 0;
    while (wall_s < 0.2 * budget_s || k < 2 || quiet < 1) {
      const long before = sim.neighbor_list_builds(), reorders = sim.reorders();
      const auto t0 = Clock::now();
      sim.advance();
      const double dt = seconds_since(t0);
      wall_s += dt;
      ++k;
      if (sim.neighbor_list_builds() == before) quiet_s += dt, ++quiet;
      if (replay) {
        // A reorder permutes the particles: the run rebuilt, and so must the replay.
        const bool reordered = sim.reorders() != reorders;
        const auto tr = Clock::now();
        if (reordered) replay->build(P.x, P.y, P.fluid);
        else replay->update(P.x, P.y, P.fluid);
        r.replay_s += seconds_since(tr);
        r.replay_entries += static_cast<double>(replay->pair_count());
        // The run's own entries now: its lists are private, so a grid of
        // its kind follows the same rebuild rule (not timed).
        if (reordered) run_lists.build(P.x, P.y, P.fluid);
        else run_lists.update(P.x, P.y, P.fluid);
        r.run_entries += static_cast<double>(run_lists.pair_count());
      }
    }
    r.step_s = std::min(r.step_s, wall_s / k);
    r.quiet_step_s = std::min(r.quiet_step_s, quiet_s / quiet);
    steps += k;
    // The run's memory is all there once it has rebuilt its lists (its
    // second list buffer), or at the end: its peak is read then, before
    // the grid below adds lists of its own.
    if (!peak_read) {
      if (sim.neighbor_list_builds() == builds0 && segment < 4) continue;
      r.peak_bytes = peak_resident_bytes();
      peak_read = true;
    }
    // Neighbour search alone, right after the segment's steps, so the
    // rebuilds and the steps are timed in the same minutes (this VM's speed
    // moves between minutes): forced rebuilds of lists at the run's skin
    // then, of the positions then. Before each, the positions are written
    // afresh on the threads the integrator's drift writes them on
    // (sph::for_particle_blocks()), as before every rebuild of a run: a
    // rebuild reads them from the cores that wrote them, as in the run.
    sph::NeighborGrid grid(sim.setup().box, sim.support(), sim.neighbor_skin() / sim.support());
    Eigen::ArrayXd bx = P.x, by = P.y;
    const auto rewrite_positions = [&] {
      sph::for_particle_blocks(P.fluid, N, [&](int lo, int hi) {
        for (int i = lo; i < hi; ++i) bx[i] = P.x[i], by[i] = P.y[i];
      });
    };
    grid.build(bx, by, P.fluid);  // sizes its buffers
    if (options.phases) grid.time_phases(&r.phases);
    const auto tb = Clock::now();
    int builds = 0;
    double built_s = 0.0;
    while (seconds_since(tb) < 0.04 * budget_s || builds < 2) {
      rewrite_positions();
      const auto t1 = Clock::now();
      grid.build(bx, by, P.fluid);
      built_s += seconds_since(t1);
      ++builds;
    }
    r.build_s = std::min(r.build_s, built_s / builds);
    r.forced_s += built_s;
  }
  r.rebuilds = sim.neighbor_list_builds() - builds0;
  r.reorders = sim.reorders() - reorders0;
  if (replay) {
    r.replay_rebuilds = replay->builds() - 2;
    r.replay_entries /= steps;
    r.run_entries /= steps;
    r.replay_s /= steps;
    r.replay_skin = replay->skin() / sim.support();
  }
  r.skin = sim.neighbor_skin() / sim.support();
  sph::NeighborGrid grid(sim.setup().box, sim.support(), r.skin);
  grid.build(P.x, P.y, P.fluid);

  // Reordering by cell, on a copy of the particles, with the rebuild it forces.
  sph::Particles copy = P;
  sph::CellReorder reorder;
  const auto tr = Clock::now();
  int reorders = 0;
  while (seconds_since(tr) < 0.2 * budget_s || reorders < 2) {
    reorder.apply(copy, grid);
    grid.build(copy.x, copy.y, copy.fluid);
    ++reorders;
  }
  r.reorder_s = seconds_since(tr) / reorders;

  // Publishing: fill and encode every chunk of one snapshot, as the solver does.
  sphlcm::state_chunk_t chunk;
  std::vector<uint8_t> buffer;
  const auto tp = Clock::now();
  const int per = config.output.chunk_particles;
  for (int lo = 0; lo < N; lo += per) {
    const int k = std::min(per, N - lo);
    chunk.n = k;
    chunk.kind.assign(k, 0);
    for (auto [dst, src] : {std::pair{&chunk.x, &P.x}, {&chunk.y, &P.y}, {&chunk.u, &P.u},
                            {&chunk.v, &P.v}, {&chunk.rho, &P.rho}, {&chunk.p, &P.p}})
      dst->assign(src->data() + lo, src->data() + lo + k);
    buffer.resize(chunk.getEncodedSize());
    chunk.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
  }
  r.publish_s = seconds_since(tp);

  r.particles = N;
  r.threads = threads;
  r.steps = steps;
  r.evaluations = config.time.integrator == sph::IntegratorKind::Leapfrog ? 1 : 2;
  r.h_over_dx = config.sph.h_over_dx;
  r.list_entries = static_cast<double>(grid.pair_count());
  r.state_every = config.output.state_every;
  std::snprintf(r.integrator, sizeof r.integrator, "%s", sph::to_string(config.time.integrator));
  std::snprintf(r.order, sizeof r.order, "%s", shuffle ? "random" : config.sph.reorder_every ? "cell" : "build");
  return r;
}

// Runs measure() in a child process; returns false if it failed.
bool measure_in_child(const std::string& name, double n, int threads, const Options& options, Row& row) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    close(fds[0]);
    int code = 0;
    try {
      const Row r = measure(name, n, threads, options);
      code = write(fds[1], &r, sizeof r) == static_cast<ssize_t>(sizeof r) ? 0 : 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sph_bench: %s: %s\n", name.c_str(), e.what());
      code = 2;
    }
    _exit(code);
  }
  close(fds[1]);
  const bool got = read(fds[0], &row, sizeof row) == static_cast<ssize_t>(sizeof row);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return got && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// The --phases table's rows of one measurement: each thread's time in each
// phase of the forced rebuilds, and the whole rebuild, in us per rebuild.
void add_phase_rows(const std::string& name, const Row& r, std::vector<std::string>& rows) {
  const sph::PhaseTimes& p = r.phases;
  if (p.calls == 0) return;
  for (int t = 0; t < std::min(p.threads, sph::PhaseTimes::kThreads); ++t) {
    std::string line = "| " + name + " | " + std::to_string(r.particles) + " | " + std::to_string(r.threads) + " | " +
                       std::to_string(t) + " |";
    double all = 0;
    char cell[32];
    for (int k = 0; k < sph::NeighborGrid::kBuildPhases; ++k) {
      all += p.seconds[t][k];
      std::snprintf(cell, sizeof cell, " %.1f |", 1e6 * p.seconds[t][k] / p.calls);
      line += cell;
    }
    std::snprintf(cell, sizeof cell, " %.1f | %.1f |\n", 1e6 * all / p.calls, 1e6 * r.forced_s / p.calls);
    rows.push_back(line + cell);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> sizes{2e3, 1e4, 1e5, 1e6};
  std::vector<double> threads{1, static_cast<double>(omp_get_num_procs())};
  std::vector<std::string> cases{"poiseuille", "cylinder_lattice_re003"};
  Options options;
  // regularisation=none: the lattice case file ships the transport velocity
  // since issue 11; the tables of docs/performance.md time the bare pair loop.
  options.overrides = {"sph.h_over_dx=1", "time.integrator=leapfrog", "sph.regularisation=none"};
  for (int i = 1; i < argc; i += 2) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--shuffle")) {
      options.shuffle = true;
      --i;  // a flag: no value
    } else if (!std::strcmp(argv[i], "--phases")) {
      options.phases = true;
      --i;
    } else if (has_value && !std::strcmp(argv[i], "--sizes")) sizes = parse_list(argv[i + 1]);
    else if (has_value && !std::strcmp(argv[i], "--threads")) threads = parse_list(argv[i + 1]);
    else if (has_value && !std::strcmp(argv[i], "--seconds")) options.budget_s = std::stod(argv[i + 1]);
    else if (has_value && !std::strcmp(argv[i], "--case")) cases = {argv[i + 1]};
    else if (has_value && !std::strcmp(argv[i], "--set")) options.overrides.push_back(argv[i + 1]);
    else if (has_value && !std::strcmp(argv[i], "--skin")) {
      sph::NeighborGrid::Skin skin;
      if (!std::strcmp(argv[i + 1], "adaptive")) skin.adaptive = true;
      else if (char* end; (skin.fraction = std::strtod(argv[i + 1], &end)) < 0 || *end || end == argv[i + 1]) {
        std::fprintf(stderr, "sph_bench: --skin takes 'adaptive' or a fraction of the support >= 0, not '%s'\n",
                     argv[i + 1]);
        return 2;
      }
      options.replay_skin = skin;
    } else {
      std::fprintf(stderr,
                   "usage: sph_bench [--sizes a,b,..] [--threads 1,2] [--seconds S] [--case NAME] "
                   "[--shuffle] [--skin adaptive|FRACTION] [--phases] [--set key=value]...\n");
      return 2;
    }
  }
  try {
    for (const auto& name : cases) sized_config(name, sizes.front(), options.overrides);  // bad --set: fail now
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sph_bench: %s\n", e.what());
    return 2;
  }
  std::printf("| case | particles | h/dx | integrator | order | threads | steps timed | particle-updates/s "
              "| pair interactions/s | ns / particle / step | peak bytes / particle | rebuilds "
              "| rebuilds / step | skin / support | one rebuild / step | rebuild share | reorder / step "
              "| publish / step |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  int failures = 0;
  std::vector<std::string> replay_rows, phase_rows;
  for (const auto& name : cases)
    for (double n : sizes)
      for (double t : threads) {
        Row r;
        if (!measure_in_child(name, n, static_cast<int>(t), options, r)) {
          std::fprintf(stderr, "sph_bench: %s at %g particles, %g threads failed\n", name.c_str(), n, t);
          ++failures;
          continue;
        }
        const double updates = r.particles / r.step_s;
        const double per_step = static_cast<double>(r.rebuilds) / r.steps;
        std::printf("| %s | %d | %g | %s | %s | %d | %d | %.3g | %.3g | %.0f | %.0f | %ld | %.3f | %.3f | %.2f | %.1f %% "
                    "| %.2f %% | %.3f %% |\n",
                    name.c_str(), r.particles, r.h_over_dx, r.integrator, r.order, r.threads, r.steps, updates,
                    r.list_entries * r.evaluations / r.step_s, 1e9 / updates,
                    (r.peak_bytes - r.baseline_bytes) / r.particles, r.rebuilds, per_step, r.skin,
                    r.build_s / r.quiet_step_s, 100 * per_step * r.build_s / r.quiet_step_s,
                    100 * static_cast<double>(r.reorders) / r.steps * r.reorder_s / r.step_s,
                    100 * r.publish_s / (r.step_s * r.state_every));
        std::fflush(stdout);
        if (options.replay_skin) {
          char line[512];
          std::snprintf(line, sizeof line, "| %s | %d | %d | %s | %.3f | %.3f | %.3f | %.3f | %.3f |\n", name.c_str(),
                        r.particles, r.threads, options.replay_skin->adaptive ? "adaptive" : "fixed", r.replay_skin,
                        static_cast<double>(r.replay_rebuilds) / r.steps, r.replay_entries / r.run_entries,
                        r.replay_s / r.quiet_step_s,
                        (r.quiet_step_s * r.replay_entries / r.run_entries + r.replay_s) / r.step_s);
          replay_rows.push_back(line);
        }
        if (options.phases) add_phase_rows(name, r, phase_rows);
      }
  if (options.replay_skin) {
    std::printf("\n| case | particles | threads | replay skin | its skin at the end / support | rebuilds / step "
                "| entries / run's | grid time / step | est. step / run's |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& line : replay_rows) std::fputs(line.c_str(), stdout);
  }
  if (options.phases) {
    std::printf("\n| case | particles | threads | thread |");
    for (const char* phase : sph::NeighborGrid::kBuildPhaseNames) std::printf(" %s |", phase);
    std::printf(" all phases | whole rebuild |\n|---|---|---|---|");
    for (int p = 0; p < sph::NeighborGrid::kBuildPhases + 2; ++p) std::printf("---|");
    std::printf("\n");
    for (const auto& line : phase_rows) std::fputs(line.c_str(), stdout);
  }
  return failures ? 1 : 0;
}
