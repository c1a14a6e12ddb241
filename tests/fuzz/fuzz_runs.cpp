// libFuzzer target: the run results one campaign process sends another (sim/run_record.cpp,
// Campaign::unpack). Bad bytes must end in Error and nothing else; accepted bytes that complete
// the campaign must reduce to summaries without a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "radreg/engine/error.hpp"
#include "runs_campaign.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  radreg::sim::Campaign c = radreg::fuzz::runsCampaign();
  try {
    c.unpack(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const radreg::Error&) {
    return 0;
  }
  for (int s = 0; s < c.studies(); ++s)
    for (int k = 0; k < c.study(s).runs(); ++k)
      if (!c.study(s).done(k)) return 0;
  (void)c.summaries(1);
  return 0;
}
