// libFuzzer target: what `radreg serve` takes from the network. The input is a sequence of
// datagrams, each a 2-octet length (MSB first) and that many octets, fed through DatagramFeed
// (the service's data path: ORADIS unwrapping, data blocks, CAT048/CAT021/CAT034 decoding) and
// through the CAT063 decoder. Every datagram is counted, a malformed one never escapes the feed
// as an exception, and CAT063 that decodes encodes back to the same records.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/cat063.hpp"
#include "radreg/pipeline/datagram_feed.hpp"

namespace {

using namespace radreg;
using namespace radreg::pipeline;

class Datagrams final : public DatagramSource {
 public:
  explicit Datagrams(std::vector<std::vector<std::uint8_t>> d) : d_(std::move(d)) {}
  bool pop(Datagram& out) override {
    if (at_ == d_.size()) return false;
    out.payload = d_[at_++];
    return true;
  }

 private:
  std::vector<std::vector<std::uint8_t>> d_;
  std::size_t at_ = 0;
};

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "%s\n", what);
  std::abort();
}

bool same(const asterix::Cat063Record& a, const asterix::Cat063Record& b) {
  auto rg = [](const auto& x, const auto& y) {
    return x.has_value() == y.has_value() && (!x || (x->gain == y->gain && x->bias_m == y->bias_m));
  };
  return a.data_source.sac == b.data_source.sac && a.data_source.sic == b.data_source.sic &&
         a.service == b.service && a.time_of_day_s == b.time_of_day_s &&
         a.sensor.sac == b.sensor.sac && a.sensor.sic == b.sensor.sic &&
         a.connection == b.connection && a.psr_nogo == b.psr_nogo && a.ssr_nogo == b.ssr_nogo &&
         a.time_bias_s == b.time_bias_s && rg(a.ssr_range, b.ssr_range) &&
         a.ssr_azimuth_rad == b.ssr_azimuth_rad && rg(a.psr_range, b.psr_range) &&
         a.psr_azimuth_rad == b.psr_azimuth_rad && a.psr_elevation_rad == b.psr_elevation_rad;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::vector<std::uint8_t>> datagrams;
  for (std::size_t pos = 0; pos + 2 <= size && datagrams.size() < 64;) {
    const std::size_t len =
        std::min<std::size_t>((std::size_t{data[pos]} << 8) | data[pos + 1], size - pos - 2);
    datagrams.emplace_back(data + pos + 2, data + pos + 2 + len);
    pos += 2 + len;
  }
  for (const auto& d : datagrams) {
    try {
      const std::vector<asterix::Cat063Record> records = asterix::decodeCat063(d, "fuzz");
      const std::vector<asterix::Cat063Record> again =
          asterix::decodeCat063(asterix::encodeCat063(records), "again");
      if (again.size() != records.size()) fail("CAT063 re-encoded to another record count");
      for (std::size_t i = 0; i < records.size(); ++i)
        if (!same(records[i], again[i])) fail("CAT063 re-encoded to another record");
    } catch (const InputError&) {
    }
  }
  const Vec3 sigma(50.0, 1e-3, 1e-3);
  const std::vector<RadarSite> sites = {RadarSite{"A", Vec3(0.0, 0.0, 0.0), sigma},
                                        RadarSite{"B", Vec3(30e3, 0.0, 0.0), sigma}};
  Datagrams source(datagrams);
  DatagramFeed feed(source, "fuzz", sites, {{1, 1}, {1, 2}}, nullptr);
  FeedItem item;
  std::size_t items = 0;
  while (feed.next(item)) ++items;  // an InputError here is a finding: the feed must go on
  if (feed.datagramCounts().datagrams != static_cast<std::int64_t>(datagrams.size()))
    fail("a datagram was not counted");
  if (items > 0 && feed.counts().plots_used + feed.counts().references_used == 0 &&
      feed.counts().north_markers == 0)
    fail("items from no plot, reference or north marker");
  return 0;
}
