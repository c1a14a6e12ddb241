// Registers two radars through the installed headers and libraries; exits 0 if the biases
// of a nearly noise-free simulation are recovered.
#include <radreg/engine/pairwise_estimator.hpp>
#include <radreg/pipeline/pipeline.hpp>
#include <radreg/report/report.hpp>
#include <radreg/service/service.hpp>
#include <radreg/sim/scenario.hpp>
#include <radreg/sim/simulator.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

int main() {
  using namespace radreg;
  sim::Scenario sc;
  sc.name = "consumer";
  sc.period_s = 4.0;
  sc.duration_s = 200.0;
  const Vec3 sigma(0.5, 0.003 * kDegToRad, 0.003 * kDegToRad);
  auto radar = [&](const char* id, const Vec3& position, const BiasVec& bias) {
    sim::RadarSpec r;  // a site (pipeline::SiteSpec) and its simulated truth
    r.id = id;
    r.position = position;
    r.sigma = sigma;
    r.bias = bias;
    return r;
  };
  sc.radars = {radar("A", Vec3(-5000, 0, 0), BiasVec::Zero()),
               radar("B", Vec3(5000, 0, 0),
                     (BiasVec() << 40.0, -0.2 * kDegToRad, 0.1 * kDegToRad, 0.0, 0.0).finished())};
  sc.targets = {{"T1", Vec3(60000, 40000, 9000), Vec3(-200, 30, 0)},
                {"T2", Vec3(-50000, 70000, 4000), Vec3(150, -100, 0)},
                {"T3", Vec3(20000, -80000, 7000), Vec3(0, 220, 0)}};
  sc.validate();
  auto model = std::make_shared<const AdditivePolarBias>();
  std::mt19937_64 rng(sim::runSeed(1, 0));
  const sim::SimulatedRun run = sim::simulateRun(sc, *model, rng);
  PairwiseEstimator est(sc.sites(), {0, 1}, model);
  for (const Scan& scan : run.scans) est.addScan(scan);
  const BiasEstimate e = est.estimate();
  std::printf("%s\n", e.briefReport().c_str());
  const VecX err = e.mean - sc.trueBias();
  bool ok = e.status == SolveStatus::kObservable;
  for (int i = 0; i < err.size(); ++i)
    ok = ok && std::abs(err[i]) <= 10.0 * e.sigma[i];  // 0 if fixed
  std::printf("range bias of B: %.2f m (true 40 m)\n", e.radarBias(1)[kRange]);
  // The same reports through the public pipeline, one radar's scan at a time, labelled.
  pipeline::Network net;
  net.sites = sc.sites();
  pipeline::PipelineOptions options;
  options.association.mode = association::AssociationMode::kTruth;
  options.direct_labels = true;
  pipeline::Pipeline p(net, model, options);
  for (const Scan& scan : run.scans)
    for (RadarIndex r = 0; r < 2; ++r) {
      pipeline::RadarScan rs{scan.time_s, r, {}, {}};
      for (const Report& rep : scan.reports)
        if (rep.radar == r) {
          rs.reports.push_back(rep);
          rs.labels.push_back(rep.target);
        }
      p.addRadarScan(rs);
    }
  p.finish();
  const BiasEstimate pe = p.estimate();
  for (int i = 0; i < err.size(); ++i) ok = ok && pe.mean[i] == e.mean[i];
  std::printf("through the pipeline: %s\n", pe.briefReport().c_str());
  // The same document `radreg register --json` prints.
  const auto doc = report::registerJson(p, pe, p.diagnostics());
  ok = ok && doc.at("radars").size() == 2;
  std::printf("register document: %zu radars\n", doc.at("radars").size());
  // The service's sockets on free loopback ports, opened and closed.
  service::ServiceOptions so;
  so.udp = {service::parseEndpoint("127.0.0.1:0", "udp")};
  so.http = service::parseEndpoint("127.0.0.1:0", "http");
  service::Service svc(so);
  svc.start();
  const std::uint16_t udp = svc.udpPorts().at(0), http = svc.httpPort();
  ok = ok && udp != 0 && http != 0;
  svc.stop();
  std::printf("service: udp port %u, http port %u\n", unsigned{udp}, unsigned{http});
  return ok ? 0 : 1;
}
