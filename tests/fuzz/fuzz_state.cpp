// libFuzzer target: the state file reader (pipeline/state_io) and the restore behind it. Bad
// input must end in InputError and nothing else; an accepted state must write back to the same
// text, and a pipeline restored from it must take more reports and solve without a crash.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/pipeline/state_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radreg::pipeline;
  const std::string text(reinterpret_cast<const char*>(data), size);
  PipelineState state;
  try {
    state = stateFromJson(text, "fuzz");
  } catch (const radreg::InputError&) {
    return 0;
  }
  const std::string written = stateToJson(state);
  try {
    if (stateToJson(stateFromJson(written, "fuzz (written back)")) != written) {
      std::fprintf(stderr, "a state does not read back to the text it was written as\n");
      std::abort();
    }
  } catch (const radreg::InputError& e) {
    std::fprintf(stderr, "an accepted state was refused once written back: %s\n", e.what());
    std::abort();
  }
  // The pipeline the state says it came from, restored, then a few more scans. The tool takes
  // its radars from the sites file and refuses a state of others; here they come from the
  // state, so a size bound keeps the dense 3M x 3M matrices within the fuzzer's memory.
  if (state.sites.size() > 64) return 0;
  std::unique_ptr<Pipeline> p;
  try {
    Network net;
    net.sites = state.sites;
    PipelineOptions o;
    o.estimator.kind = state.kind;
    o.estimator.fusion = state.fusion;
    o.window_s = state.window_s;
    o.direct_labels = state.direct_labels;
    o.association.mode = state.direct_labels ? radreg::association::AssociationMode::kTruth
                                             : radreg::association::AssociationMode::kEstimated;
    p = std::make_unique<Pipeline>(net, std::make_shared<const radreg::AdditivePolarBias>(), o);
    p->restore(state);
  } catch (const radreg::InputError&) {
    return 0;
  }
  const double t0 = std::isfinite(p->time()) ? p->time() : 0.0;
  for (int k = 1; k <= 3; ++k)
    for (radreg::RadarIndex r = 0; r < static_cast<radreg::RadarIndex>(state.sites.size()); ++r) {
      RadarScan s;
      s.time_s = t0 + 4.0 * k;
      s.radar = r;
      for (int t = 0; t < 3; ++t) {
        const radreg::Vec3 target(-20000.0 + 20000.0 * t + 200.0 * 4.0 * k, 30000.0, 3000.0);
        radreg::Report rep;
        rep.radar = r;
        rep.polar =
            radreg::polarFromEnu(target - state.sites[static_cast<std::size_t>(r)].position);
        s.reports.push_back(rep);
        s.labels.push_back(static_cast<std::uint64_t>(t));
      }
      p->addRadarScan(s);
    }
  p->finish();
  (void)p->estimate();
  return 0;
}
