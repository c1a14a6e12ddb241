// libFuzzer target: the reports CSV reader and the pipeline behind it (trackers, front end,
// estimator). Bad input must end in InputError and nothing else; accepted reports must reach
// the estimator without a crash, and write out as CSV that reads back to the same rows.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

#include "fuzz_sites.hpp"
#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/pipeline/reports_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radreg::pipeline;
  using fuzz::rows;
  static const std::vector<radreg::RadarSite> kSites = fuzz::sites();
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<RadarScan> scans;
  bool labelled = false;
  try {
    std::istringstream in(text);
    scans = readReportsCsv(in, "fuzz", kSites, &labelled);
  } catch (const radreg::InputError&) {
    return 0;
  }
  std::ostringstream out;
  writeReportsCsv(out, scans, kSites, labelled);
  try {
    std::istringstream again(out.str());
    bool labelled_again = false;
    const auto back = readReportsCsv(again, "fuzz (written back)", kSites, &labelled_again);
    if (rows(back) != rows(scans) || labelled_again != labelled) {
      std::fprintf(stderr, "written back: %zu rows, read %zu\n", rows(scans), rows(back));
      std::abort();
    }
  } catch (const radreg::InputError& e) {
    std::fprintf(stderr, "accepted reports were refused once written back: %s\n", e.what());
    std::abort();
  }
  // Both paths of the pipeline; an input's reports are used or counted, never lost.
  for (const bool direct : {false, true}) {
    if (direct && !labelled) continue;
    PipelineOptions o;
    o.association.mode = direct || labelled ? radreg::association::AssociationMode::kTruth
                                            : radreg::association::AssociationMode::kEstimated;
    o.direct_labels = direct;
    Network net;
    net.sites = kSites;
    Pipeline p(net, std::make_shared<const radreg::AdditivePolarBias>(), o);
    for (const RadarScan& s : scans) p.addRadarScan(s);
    p.finish();
    if (p.counts().received != static_cast<std::int64_t>(rows(scans))) std::abort();
    (void)p.estimate();
  }
  return 0;
}
