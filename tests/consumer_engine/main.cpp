// Two radars registered with the engine alone, from its own noise-free reports of three
// straight-flying targets, through the umbrella header. Exits 0 if the biases come back.
#include <radreg/radreg.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

int main() {
  using namespace radreg;
  const Vec3 sigma(1.0, 0.01 * kDegToRad, 0.01 * kDegToRad);
  const std::vector<RadarSite> sites = {{"A", Vec3(-5000, 0, 0), sigma},
                                        {"B", Vec3(5000, 0, 0), sigma}};
  const Vec3 bias_b(40.0, -0.2 * kDegToRad, 0.1 * kDegToRad);  // range, azimuth, elevation
  const Vec3 p0[3] = {{60000, 40000, 9000}, {-50000, 70000, 4000}, {20000, -80000, 7000}};
  const Vec3 v[3] = {{-200, 30, 0}, {150, -100, 0}, {0, 220, 0}};
  PairwiseEstimator est(sites, {0, 1}, std::make_shared<const AdditivePolarBias>());
  for (int k = 1; k <= 50; ++k) {
    Scan scan;
    scan.time_s = 4.0 * k;
    for (RadarIndex r = 0; r < 2; ++r)
      for (std::uint64_t t = 0; t < 3; ++t) {
        Vec3 z = polarFromEnu(p0[t] + scan.time_s * v[t] - sites[r].position);
        if (r == 1) z += bias_b;
        scan.reports.push_back({r, t, z});
      }
    est.addScan(scan);
  }
  const BiasEstimate e = est.estimate();
  const BiasVec a = e.radarBias(0), b = e.radarBias(1);
  std::printf("%s; range bias of B %.3f m (true 40)\n", e.briefReport().c_str(), b[kRange]);
  bool ok = e.status == SolveStatus::kObservable;
  for (int i = 0; i < 3; ++i)
    ok = ok && std::abs(b[i] - a[i] - bias_b[i]) < 1e-3 * (i ? 1e-3 : 1.0);
  return ok ? 0 : 1;
}
