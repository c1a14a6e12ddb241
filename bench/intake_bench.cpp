// Reports per second through `radreg register`'s data path, for a reports CSV and an ASTERIX
// recording of the same simulated run (network-wgs84: four radars, 6,000+ plots): parsing alone,
// and parsing with the whole registration (the pipeline, the estimator and its final estimate),
// labelled (the CSV's target column, the plots' Mode S addresses) and through the local trackers
// and the estimated association; and plots each stamped at its own time (three radars, 100
// aircraft, 600 s, from the generator apart from sim/ of tests/plot_times_generator.hpp) through
// the revolutions of the local trackers. One thread; items per second are reports (plots) per
// second.
//
//   intake_bench [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "plot_times_generator.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/feed.hpp"
#include "radreg/pipeline/registration.hpp"
#include "radreg/pipeline/reports_csv.hpp"
#include "radreg/pipeline/sites.hpp"
#include "radreg/sim/asterix_writer.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"

namespace {

using namespace radreg;

struct Data {
  pipeline::Sites sites;
  std::string csv, csv_unlabelled;
  std::string asterix;
  std::int64_t reports = 0;
};

const Data& data() {
  static const Data d = [] {
    Data out;
    const std::string path = RADREG_BENCH_SCENARIO;
    const sim::Scenario sc = sim::loadScenario(path);
    out.sites = pipeline::loadSites(path);
    const AdditivePolarBias model;
    const std::uint64_t seed = sim::runSeed(sc.seed, 0);
    std::vector<pipeline::RadarScan> scans;
    for (const auto& s : sim::simulateRadarScans(sc, model, seed)) scans.push_back(s);
    for (const auto& s : scans) out.reports += static_cast<std::int64_t>(s.reports.size());
    std::ostringstream csv, plain;
    pipeline::writeReportsCsv(csv, scans, sc.sites(), true);
    pipeline::writeReportsCsv(plain, scans, sc.sites(), false);
    out.csv = csv.str();
    out.csv_unlabelled = plain.str();
    const auto rec = sim::asterixRecording(sc, scans, {});
    out.asterix.assign(rec.bytes.begin(), rec.bytes.end());
    return out;
  }();
  return d;
}

pipeline::Recording readAsterix(const Data& d) {
  std::istringstream in(d.asterix);
  const auto frame = d.sites.frame();
  return pipeline::readRecording(in, "bench.ast", d.sites.sites(), d.sites.asterixSources(),
                                 frame ? &*frame : nullptr);
}

BiasEstimate registerFeed(const Data& d, pipeline::RecordedFeed& feed, bool together) {
  pipeline::Network net;
  net.sites = d.sites.sites();
  const auto frame = d.sites.frame();
  if (frame) net.earth_centre_m = frame->earthCentre();
  pipeline::RegistrationOptions o;
  o.pipeline.estimator.threads = 1;
  pipeline::Registration reg(net, std::make_shared<const AdditivePolarBias>(), o);
  reg.run(feed, together);
  reg.pipeline().finish();
  return reg.pipeline().estimate();
}

void BM_ParseCsv(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) {
    std::istringstream in(d.csv);
    bool labelled = false;
    benchmark::DoNotOptimize(pipeline::readReportsCsv(in, "bench.csv", d.sites.sites(), &labelled));
  }
  state.SetItemsProcessed(state.iterations() * d.reports);
}

void BM_ParseAsterix(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) benchmark::DoNotOptimize(readAsterix(d));
  state.SetItemsProcessed(state.iterations() * d.reports);
}

void registerCsv(benchmark::State& state, const std::string& text) {
  const Data& d = data();
  for (auto _ : state) {
    std::istringstream in(text);
    bool labelled = false;
    auto scans = pipeline::readReportsCsv(in, "bench.csv", d.sites.sites(), &labelled);
    const bool together = pipeline::scansTogether(scans);
    pipeline::RecordedFeed feed(std::move(scans), {}, labelled);
    benchmark::DoNotOptimize(registerFeed(d, feed, together));
  }
  state.SetItemsProcessed(state.iterations() * d.reports);
}

void BM_RegisterCsvLabelled(benchmark::State& state) { registerCsv(state, data().csv); }
void BM_RegisterCsvEstimated(benchmark::State& state) { registerCsv(state, data().csv_unlabelled); }

void BM_RegisterAsterix(benchmark::State& state) {
  const Data& d = data();
  for (auto _ : state) {
    pipeline::Recording rec = readAsterix(d);
    const bool together = pipeline::scansTogether(rec.scans);
    pipeline::RecordedFeed feed(std::move(rec.scans), std::move(rec.references), rec.labelled,
                                std::move(rec.north));
    benchmark::DoNotOptimize(registerFeed(d, feed, together));
  }
  state.SetItemsProcessed(state.iterations() * d.reports);
}

// Plots at their own times, unlabelled: the local trackers take antenna revolutions.
void BM_RegisterPlotTimesEstimated(benchmark::State& state) {
  std::mt19937_64 rng(20261224);
  const auto aircraft = plot_times::drawAircraft(rng, 100);
  const auto plots = plot_times::generate(aircraft, rng, 600.0, 0.9);
  std::vector<RadarSite> sites;
  for (const auto& r : plot_times::kRadars) sites.push_back({r.id, r.site, r.sigma});
  std::vector<pipeline::RadarScan> scans;
  for (const auto& p : plots) {
    pipeline::RadarScan s;
    s.time_s = p.time_s;
    s.radar = p.radar;
    s.reports.push_back({p.radar, 0, p.measured});
    scans.push_back(std::move(s));
  }
  for (auto _ : state) {
    pipeline::Network net;
    net.sites = sites;
    pipeline::RegistrationOptions o;
    o.pipeline.estimator.threads = 1;
    pipeline::Registration reg(net, std::make_shared<const AdditivePolarBias>(), o);
    pipeline::RecordedFeed feed(scans, {}, false);
    reg.run(feed, false);
    reg.pipeline().finish();
    benchmark::DoNotOptimize(reg.pipeline().estimate());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(plots.size()));
}

BENCHMARK(BM_ParseCsv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseAsterix)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RegisterCsvLabelled)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RegisterCsvEstimated)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RegisterAsterix)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RegisterPlotTimesEstimated)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
