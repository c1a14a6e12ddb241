// Soak: a long labelled feed through the pipeline in which trackers reuse their track numbers.
// Prints the resident memory and the estimate's consistency every `--every` scans: memory must
// stay flat once the first targets have been retired, and the estimate stay within its sigma.
//
//   soak_bench [--scans N] [--every K] [--estimator pseudo|dynamic] [--targets T]
//
// 2 radars 5 km apart scanning together every 4 s, T labels, each an aircraft flying straight
// for 400-800 s, then silent for 150 s (longer than the dynamic estimator's retire_after_s),
// then a new aircraft under the same label.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <string>

#include "radreg/engine/geometry.hpp"
#include "radreg/engine/statistics.hpp"
#include "radreg/pipeline/pipeline.hpp"

namespace {

using namespace radreg;

double residentMb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return -1.0;
}

struct Aircraft {
  Vec3 p0, v;
  double start_s, end_s;
};

constexpr double kSilence = 150.0;

Aircraft draw(std::mt19937_64& rng, double now) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Aircraft a;
  const double r = 20000.0 + 60000.0 * u(rng), b = 2.0 * kPi * u(rng);
  const double speed = 100.0 + 150.0 * u(rng), course = 2.0 * kPi * u(rng);
  a.v = Vec3(speed * std::sin(course), speed * std::cos(course), 0.0);
  a.p0 = Vec3(r * std::sin(b), r * std::cos(b), 2000.0 + 9000.0 * u(rng)) - now * a.v;
  a.start_s = now;
  a.end_s = now + 400.0 + 400.0 * u(rng);
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  long scans = 100000, every = 10000;
  int targets = 20;
  std::string estimator = "dynamic";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scans"))
      scans = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--every"))
      every = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--targets"))
      targets = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--estimator"))
      estimator = argv[i + 1];
    else {
      std::fprintf(stderr,
                   "usage: soak_bench [--scans N] [--every K] [--targets T] "
                   "[--estimator pseudo|dynamic]\n");
      return 2;
    }
  }
  pipeline::Network net;
  const Vec3 sigma(50.0, 0.1 * kDegToRad, 0.1 * kDegToRad);
  net.sites = {{"R1", Vec3(-2500, 0, 0), sigma}, {"R2", Vec3(2500, 0, 0), sigma}};
  net.process_noise.default_mps2 = 0.0;
  pipeline::PipelineOptions o;
  o.estimator.kind = pipeline::parseEstimatorKind(estimator);
  o.association.mode = association::AssociationMode::kTruth;
  o.direct_labels = true;
  pipeline::Pipeline p(net, std::make_shared<const AdditivePolarBias>(), o);
  VecX truth = VecX::Zero(2 * kBiasDim);
  truth.segment<3>(kBiasDim) << 50.0, -0.3 * kDegToRad, 0.3 * kDegToRad;
  std::mt19937_64 rng(20261217);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Aircraft> air;
  for (int t = 0; t < targets; ++t) air.push_back(draw(rng, 0.0));
  std::printf("%10s %12s %10s %12s %10s %10s\n", "scans", "time_h", "RSS_MB", "targets_live",
              "retired", "NEES");
  for (long k = 1; k <= scans; ++k) {
    const double t = 4.0 * static_cast<double>(k);
    for (auto& a : air)
      if (t > a.end_s + kSilence) a = draw(rng, t);  // the same label, a new aircraft
    for (RadarIndex r = 0; r < 2; ++r) {
      pipeline::RadarScan s{t, r, {}, {}};
      for (std::size_t i = 0; i < air.size(); ++i) {
        if (t > air[i].end_s) continue;  // landed; its label is silent
        Vec3 z = polarFromEnu(air[i].p0 + t * air[i].v - net.sites[r].position) +
                 truth.segment<3>(kBiasDim * r);
        for (int c = 0; c < 3; ++c) z[c] += sigma[c] * g(rng);
        z[kAzimuth] = wrapAngle(z[kAzimuth]);
        s.reports.push_back({r, i, z});
        s.labels.push_back(i);
      }
      p.addRadarScan(s);
    }
    if (k % every == 0 || k == scans) {
      p.flush();
      const BiasEstimate e = p.estimate();
      VecX err = e.mean - truth;
      for (int i = kAzimuth; i < 6; i += 3) err[i] = wrapAngle(err[i]);
      const double n = e.status == SolveStatus::kObservable ? nees(err, e.covariance) : NAN;
      long live = -1, retired = -1;
      if (const auto* d = dynamic_cast<const DynamicEstimator*>(&p.estimator())) {
        live = static_cast<long>(d->numTargets());
        retired = static_cast<long>(d->retiredTargets());
      }
      std::printf("%10ld %12.1f %10.1f %12ld %10ld %10.2f\n", k, t / 3600.0, residentMb(), live,
                  retired, n);
      std::fflush(stdout);
    }
  }
  return 0;
}
