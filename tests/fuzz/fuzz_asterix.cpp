// libFuzzer target: the ASTERIX decoder (pipeline/asterix) and the conversion of what it reads
// into radreg's reports (pipeline/asterix_recording), raw or in final framing, for radars that
// measure elevation (one with refraction) and height; and the live reader of a feed
// (AsterixFeed), which must read the same plots as the decoder, or refuse what it refuses. Bad
// input must end in InputError and nothing else, with no read outside the buffer; what it accepts
// must write back and read back to the same values, and convert for sites in a flat and in a WGS-84
// frame.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"

namespace {

bool same(const radreg::pipeline::asterix::Decoded& a,
          const radreg::pipeline::asterix::Decoded& b) {
  if (a.plots.size() != b.plots.size() || a.adsb.size() != b.adsb.size() ||
      a.services.size() != b.services.size())
    return false;
  for (std::size_t i = 0; i < a.services.size(); ++i) {
    const auto &p = a.services[i], &q = b.services[i];
    if (p.sac != q.sac || p.sic != q.sic || p.type != q.type ||
        p.time_of_day_s != q.time_of_day_s || p.sector_deg != q.sector_deg ||
        p.rotation_period_s != q.rotation_period_s)
      return false;
  }
  for (std::size_t i = 0; i < a.plots.size(); ++i) {
    const auto &p = a.plots[i], &q = b.plots[i];
    if (p.sac != q.sac || p.sic != q.sic || p.time_of_day_s != q.time_of_day_s ||
        p.range_m != q.range_m || p.azimuth_rad != q.azimuth_rad || p.height_m != q.height_m ||
        p.flight_level != q.flight_level || p.aircraft_address != q.aircraft_address ||
        p.track_number != q.track_number || p.type != q.type || p.simulated != q.simulated)
      return false;
  }
  for (std::size_t i = 0; i < a.adsb.size(); ++i) {
    const auto &p = a.adsb[i], &q = b.adsb[i];
    if (p.sac != q.sac || p.sic != q.sic || p.time_of_day_s != q.time_of_day_s ||
        p.target_address != q.target_address || p.geometric_height_m != q.geometric_height_m ||
        p.nacp != q.nacp || p.lat_deg.has_value() != q.lat_deg.has_value())
      return false;
  }
  return true;
}

// The live reader on the same octets, as a stream in each framing: it may refuse them (only with
// InputError), and what it reads of them is what the whole-file decoder read.
void feed(const std::uint8_t* data, std::size_t size) {
  using namespace radreg::pipeline;
  const std::vector<radreg::RadarSite> sites = {
      {"A", radreg::Vec3(0, 0, 100), radreg::Vec3(50, 1e-3, 1e-3)},
      {"B", radreg::Vec3(30000, 0, 0), radreg::Vec3(50, 1e-3, 1e-3)}};
  const std::vector<AsterixSource> sources = {{0, 1}, {25, 201}};
  for (asterix::Framing framing :
       {asterix::Framing::kRaw, asterix::Framing::kFinal, asterix::Framing::kGps}) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    std::int64_t plots = 0;
    try {
      AsterixFeed f(in, "fuzz feed", sites, sources, nullptr, framing);
      Recording unit;
      while (f.next(unit)) plots = unit.counts.plots;
    } catch (const radreg::InputError&) {
      continue;
    }
    // Read whole, the same octets give the same plots.
    try {
      std::span<const std::uint8_t> bytes(data, size);
      std::vector<std::uint8_t> unwrapped;
      if (framing == asterix::Framing::kFinal) {
        unwrapped = asterix::unwrapFinal(bytes, "fuzz");
        bytes = unwrapped;
      } else if (framing == asterix::Framing::kGps) {
        unwrapped = asterix::unwrapGps(bytes, "fuzz");
        bytes = unwrapped;
      }
      if (static_cast<std::int64_t>(asterix::decode(bytes, "fuzz").plots.size()) != plots) {
        std::fprintf(stderr, "the live reader and the decoder read different plots\n");
        std::abort();
      }
    } catch (const radreg::InputError& e) {
      std::fprintf(stderr, "the live reader took what the decoder refused: %s\n", e.what());
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radreg::pipeline;
  feed(data, size);
  asterix::Decoded d;
  std::span<const std::uint8_t> in(data, size);
  std::vector<std::uint8_t> unwrapped;
  try {
    const asterix::Framing framing = asterix::detectFraming(in);
    if (framing != asterix::Framing::kRaw) {
      unwrapped = framing == asterix::Framing::kFinal ? asterix::unwrapFinal(in, "fuzz")
                                                      : asterix::unwrapGps(in, "fuzz");
      in = unwrapped;
    }
    d = asterix::decode(in, "fuzz");
  } catch (const radreg::InputError&) {
    return 0;
  }
  // Written back, what was read reads back the same (the low-resolution I021/130 position is
  // written as I021/131, so only its presence is compared).
  try {
    std::vector<std::uint8_t> bytes = asterix::encodeCat048(d.plots);
    const std::vector<std::uint8_t> adsb = asterix::encodeCat021(d.adsb);
    bytes.insert(bytes.end(), adsb.begin(), adsb.end());
    const std::vector<std::uint8_t> services = asterix::encodeCat034(d.services);
    bytes.insert(bytes.end(), services.begin(), services.end());
    if (!same(d, asterix::decode(bytes, "fuzz (written back)"))) {
      std::fprintf(stderr, "a recording does not read back to what was written\n");
      std::abort();
    }
    if (asterix::unwrapFinal(asterix::wrapFinal(bytes), "fuzz (framed)") != bytes) {
      std::fprintf(stderr, "a final-framed recording does not unwrap to its blocks\n");
      std::abort();
    }
  } catch (const radreg::InputError& e) {
    std::fprintf(stderr, "what was read could not be written back: %s\n", e.what());
    std::abort();
  }
  std::vector<radreg::RadarSite> flat = {
      {"A", radreg::Vec3(0, 0, 100), radreg::Vec3(50, 1e-3, 1e-3)},
      {"B", radreg::Vec3(30000, 0, 0), radreg::Vec3(50, 1e-3, 1e-3)}};
  flat[1].measures = radreg::Measures::kRangeAzimuthHeight;  // both kinds of radar
  std::vector<AsterixSource> sources = {{0, 1}, {25, 201}};
  const GeodeticFrame frame({48.0, 11.0, 500.0});
  std::vector<radreg::RadarSite> wgs84 = {
      frame.site("A", {48.0, 11.0, 500.0}, radreg::Vec3(50, 1e-3, 1e-3)),
      frame.site("B", {49.0, 9.0, 100.0}, radreg::Vec3(50, 1e-3, 100.0))};
  wgs84[0].refraction_k = 4.0 / 3.0;
  wgs84[1].measures = radreg::Measures::kRangeAzimuthHeight;
  for (const GeodeticFrame* f : {static_cast<const GeodeticFrame*>(nullptr), &frame}) {
    const Recording r = recordingFromAsterix(d, f ? wgs84 : flat, sources, f);
    const RecordingCounts& c = r.counts;
    if (c.plots != c.plots_used + c.plotsRejected() ||
        c.adsb != c.references_used + c.adsbRejected() ||
        c.services !=
            c.north_markers + c.services_unknown_source + c.services_no_time + c.services_other) {
      std::fprintf(stderr, "a record was neither used nor counted\n");
      std::abort();
    }
    // Read unit by unit from a stream, the recording is the same (a data block that spans two
    // final envelopes is refused there, not here: only what it reads is compared).
    std::istringstream stream(std::string(reinterpret_cast<const char*>(data), size));
    Recording streamed;
    try {
      streamed = readRecording(stream, "fuzz (streamed)", f ? wgs84 : flat, sources, f);
    } catch (const radreg::InputError&) {
      continue;
    }
    bool same_scans = streamed.scans.size() == r.scans.size() &&
                      streamed.references.size() == r.references.size() &&
                      streamed.labelled == r.labelled && streamed.counts.plots_used == c.plots_used;
    for (std::size_t i = 0; same_scans && i < r.scans.size(); ++i) {
      const auto& a = streamed.scans[i];
      const auto& b = r.scans[i];
      same_scans = a.time_s == b.time_s && a.radar == b.radar && a.labels == b.labels &&
                   a.reports.size() == b.reports.size();
      for (std::size_t k = 0; same_scans && k < a.reports.size(); ++k)
        same_scans = a.reports[k].polar == b.reports[k].polar;
    }
    if (!same_scans) {
      std::fprintf(stderr, "the streamed recording differs from the whole one\n");
      std::abort();
    }
  }
  return 0;
}
