// Throughput of the SPH core on the Poiseuille and cylinder-lattice cases at
// several sizes, with 1 thread and with all threads. Prints a Markdown table:
//   particle-updates/s = particles x steps / wall time of the stepping loop
//   pair interactions/s = neighbour pairs (each counted once per particle,
//                         i.e. twice per pair) x 2 evaluations x steps / time
//   ns / particle / step = 1e9 / particle-updates per second
//   bytes / particle    = resident memory added by building the run / particles
//   neighbour share     = time of one list build / time of one step
//   publish share       = encoding one state snapshot into chunks / time of
//                         one step x state_every (the default publishing interval)
//
//   build/bin/sph_bench [--sizes 2e3,1e4,1e5,1e6] [--threads 1,2] [--seconds 3]
#include "solver_node/solver_node.hpp"
#include "sph/simulation.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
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
  return resident * 4096;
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
    overrides.push_back("geometry.particles_across=" + std::to_string(across));
    overrides.push_back("geometry.particles_along=" + std::to_string(along));
    return sph::Config::load(path, overrides);
  }
  // Lattice: spacing L / side with side^2 ~ n sites (fluid + boundary).
  const int side = std::max(30, static_cast<int>(std::lround(std::sqrt(n))));
  char spacing[64];
  std::snprintf(spacing, sizeof spacing, "geometry.spacing=%.17g", 0.1 / side);
  overrides.push_back(spacing);
  return sph::Config::load(path, overrides);
}

struct Row {
  std::string case_name;
  int particles, threads, steps;
  double updates_per_s, pairs_per_s, ns_per_update, bytes_per_particle, neighbor_share, publish_share;
};

Row measure(const std::string& name, double n, int threads, double budget_s,
            const std::vector<std::string>& overrides) {
  omp_set_num_threads(threads);
  sph::Config config = sized_config(name, n, overrides);
  config.output.progress_period = 1e9;
  const long rss0 = resident_bytes();
  sph::Simulation sim(config);
  const long rss1 = resident_bytes();
  const int N = sim.particles().size();
  sim.advance();  // warm-up: first lists, caches
  int steps = 0;
  const auto t0 = Clock::now();
  while (seconds_since(t0) < budget_s || steps < 2) {
    sim.advance();
    ++steps;
  }
  const double step_s = seconds_since(t0) / steps;

  // Neighbour search alone: a forced rebuild of the lists.
  sph::NeighborGrid grid(sim.setup().box, 3.0 * sim.setup().h);
  grid.build(sim.particles().x, sim.particles().y);
  const auto tb = Clock::now();
  int builds = 0;
  while (seconds_since(tb) < 0.2 * budget_s || builds < 2) {
    grid.build(sim.particles().x, sim.particles().y);
    ++builds;
  }
  const double build_s = seconds_since(tb) / builds;

  // Publishing: fill and encode every chunk of one snapshot.
  sphlcm::state_chunk_t chunk;
  std::vector<uint8_t> buffer;
  const auto tp = Clock::now();
  const sph::Particles& P = sim.particles();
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
  const double publish_s = seconds_since(tp);

  Row r;
  r.case_name = name;
  r.particles = N;
  r.threads = threads;
  r.steps = steps;
  r.updates_per_s = N / step_s;
  r.pairs_per_s = double(grid.pair_count()) * 2.0 / step_s;
  r.ns_per_update = 1e9 * step_s / N;
  r.bytes_per_particle = double(rss1 - rss0) / N;
  r.neighbor_share = build_s / step_s;
  r.publish_share = publish_s / (step_s * config.output.state_every);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> sizes{2e3, 1e4, 1e5, 1e6};
  std::vector<double> threads{1, static_cast<double>(omp_get_num_procs())};
  double budget = 3.0;
  std::vector<std::string> cases{"poiseuille", "cylinder_lattice_re003"};
  std::vector<std::string> overrides;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--sizes")) sizes = parse_list(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = parse_list(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seconds")) budget = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--case")) cases = {argv[i + 1]};
    else if (!std::strcmp(argv[i], "--set")) overrides.push_back(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: sph_bench [--sizes a,b,..] [--threads 1,2] [--seconds S] [--case NAME]\n");
      return 2;
    }
  }
  std::printf("| case | particles | threads | steps timed | particle-updates/s | pair interactions/s "
              "| ns / particle / step | bytes / particle | neighbour build / step | publish / step |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& name : cases)
    for (double n : sizes)
      for (double t : threads) {
        const Row r = measure(name, n, static_cast<int>(t), budget, overrides);
        std::printf("| %s | %d | %d | %d | %.3g | %.3g | %.0f | %.0f | %.1f %% | %.2f %% |\n",
                    r.case_name.c_str(), r.particles, r.threads, r.steps, r.updates_per_s, r.pairs_per_s,
                    r.ns_per_update, r.bytes_per_particle, 100 * r.neighbor_share, 100 * r.publish_share);
        std::fflush(stdout);
      }
}
