// Cost of track-to-track association against the number of targets: the front end's time per
// batch (one radar's scan of local tracks), on the association-dense radars with T targets,
// 250 to 4000, over the same area (denser with T) or, with --constant-density, over an area
// growing with T. Local tracks are made first and not timed. Prints the table and the log-log
// slope of cost against T, measured in this one run (medians of `--reps` repetitions).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "bench_stats.hpp"
#include "radreg/association/front_end.hpp"
#include "radreg/association/tracker.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/sim/simulator.hpp"

namespace {

using namespace radreg;

// `side_m`: the square the targets start in; `range_m`: every radar's coverage.
sim::Scenario scenario(int targets, double side_m, double range_m) {
  sim::Scenario sc;
  sc.name = "association-bench";
  sc.duration_s = 120.0;
  const double pos[4][2] = {{-50e3, -50e3}, {50e3, -50e3}, {50e3, 50e3}, {-50e3, 50e3}};
  const double bias[4][3] = {
      {200, 0.5, 0.2}, {-500, -1.5, 0.5}, {350, 1.0, -0.3}, {-150, -0.8, -0.5}};
  const double period[4] = {4, 5, 10, 12}, phase[4] = {0.7, 2.3, 4.1, 9.5};
  for (int r = 0; r < 4; ++r) {
    sim::RadarSpec s;
    s.id = std::string(1, 'R') += std::to_string(r + 1);
    s.position = Vec3(pos[r][0], pos[r][1], 0.0);
    s.sigma = Vec3(50.0, 0.1 * kPi / 180, 0.1 * kPi / 180);
    s.bias << bias[r][0], bias[r][1] * kPi / 180, bias[r][2] * kPi / 180, 0.0;
    s.max_range_m = range_m;
    s.detection_probability = 0.8;
    s.period_s = period[r];
    s.phase_s = phase[r];
    s.clutter_per_scan = 10.0;
    sc.radars.push_back(s);
  }
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < targets; ++t) {
    sim::TargetSpec tg;
    tg.id = std::string(1, 'T') += std::to_string(t + 1);
    tg.position = Vec3(side_m * (u(rng) - 0.5), side_m * (u(rng) - 0.5), 2e3 + 10e3 * u(rng));
    const double speed = 80.0 + 170.0 * u(rng), course = 2.0 * kPi * u(rng);
    tg.velocity = Vec3(speed * std::sin(course), speed * std::cos(course), 0.0);
    sc.targets.push_back(tg);
  }
  sc.validate();
  return sc;
}

using bench::median;

}  // namespace

int main(int argc, char** argv) {
  int reps = 3;
  bool constant_density = false;
  std::vector<int> Ts = {250, 500, 1000, 2000, 4000};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) {
      reps = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--quick")) {
      Ts = {250, 500, 1000};
    } else if (!std::strcmp(argv[i], "--constant-density")) {
      constant_density = true;
    } else if (!std::strcmp(argv[i], "--targets") && i + 1 < argc) {
      Ts = {std::atoi(argv[++i])};
    } else {
      std::fprintf(
          stderr,
          "usage: association_bench [--reps N] [--quick] [--targets T] [--constant-density]\n");
      return 2;
    }
  }
  const auto model = std::make_shared<const AdditivePolarBias>();
  std::printf("%7s %14s %16s %12s %14s\n", "T", "tracks/batch", "ms per batch", "us per track",
              "multi-radar");
  std::vector<double> lx, ly;
  for (int T : Ts) {
    // Fixed area: the 220 km square of association-dense, 200 km coverage, so the traffic gets
    // denser with T. Constant density: 250 targets per 110 km square, the square growing with
    // T (440 km at 4000), and 400 km coverage so that every radar still sees every target.
    const double side = constant_density ? 110e3 * std::sqrt(T / 250.0) : 220e3;
    const sim::Scenario sc = scenario(T, side, constant_density ? 400e3 : 200e3);
    const auto scans = sim::simulateRadarScans(sc, *model, 5);
    // Local tracks first (not timed), as batches of one time.
    std::vector<std::vector<association::LocalTrackReport>> batches;
    std::vector<association::LocalTracker> trackers;
    for (std::size_t r = 0; r < sc.radars.size(); ++r)
      trackers.emplace_back(sc.sites()[r], association::TrackerOptions{}, 1000 * (r + 1));
    for (std::size_t k = 0; k < scans.size();) {
      const double t = scans[k].time_s;
      batches.emplace_back();
      for (; k < scans.size() && scans[k].time_s == t; ++k) {
        const auto tr =
            trackers[static_cast<std::size_t>(scans[k].radar)].scan(t, scans[k].reports);
        batches.back().insert(batches.back().end(), tr.begin(), tr.end());
      }
    }
    // Steady state: the second half of the batches is timed; the registration is fed as in a
    // real run, but only the front end's own time is counted.
    std::vector<double> per_batch;
    double tracks = 0.0, joined = 0.0;
    std::size_t timed = 0;
    for (int r = 0; r < reps; ++r) {
      association::AssociationFrontEnd fe(sc.sites(), model);
      NetworkEstimator est(sc.sites(), model, std::make_shared<const graph::GraphFusion>(1));
      double secs = 0.0;
      tracks = 0.0;
      timed = 0;
      for (std::size_t b = 0; b < batches.size(); ++b) {
        const BiasInformation info = est.information();
        const auto t0 = std::chrono::steady_clock::now();
        const Scan aligned = fe.process(batches[b], info);
        const auto t1 = std::chrono::steady_clock::now();
        if (b >= batches.size() / 2) {
          secs += std::chrono::duration<double>(t1 - t0).count();
          tracks += static_cast<double>(batches[b].size());
          ++timed;
        }
        if (!aligned.reports.empty()) est.addScan(aligned);
      }
      per_batch.push_back(secs / static_cast<double>(timed));
      // A check that the association works (the time is meaningless otherwise): the share of
      // the fused picture's tracks that join two radars or more, at the last batch.
      const auto pic = fe.picture(batches.back().front().time_s, true);
      joined = 0.0;
      for (const auto& f : pic) joined += f.members.size() >= 2 ? 1.0 : 0.0;
      joined /= std::max<double>(1.0, static_cast<double>(pic.size()));
    }
    const double ms = 1e3 * median(per_batch), per = tracks / static_cast<double>(timed);
    std::printf("%7d %14.0f %16.3f %12.2f %13.1f%%\n", T, per, ms, 1e3 * ms / per, 100.0 * joined);
    std::fflush(stdout);
    lx.push_back(std::log(static_cast<double>(T)));
    ly.push_back(std::log(ms));
  }
  std::printf("\nlog-log slope of association cost per batch against targets: %.3f\n",
              bench::slope(lx, ly));
  return 0;
}
