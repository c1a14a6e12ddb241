// ASTERIX CAT063 (sensor status, ed. 1.6) read, and a registration's estimate as its records
// (docs/asterix.md, "CAT063"). The encoder is with the others, in asterix_encode.cpp.
#include <cmath>

#include "detail/asterix_reader.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/pipeline/cat063.hpp"

namespace radreg::pipeline::asterix {
namespace {

using namespace detail;

constexpr double kAngleLsbRad = 2.0 * 3.14159265358979323846 / 65536.0;
constexpr double kNmM = 1852.0;

// FRN 1 .. 14: I063/060 is extended (FX); RE and SP are explicit.
const std::array<Item, 14> kUap063 = {
    F("I063/010", 2), F("I063/015", 1), F("I063/030", 3), F("I063/050", 2), E("I063/060"),
    F("I063/070", 2), F("I063/080", 4),  //
    F("I063/081", 2), F("I063/090", 4), F("I063/091", 2), F("I063/092", 2), kNone,
    X("RE"),          X("SP")};

double signedAt(std::span<const std::uint8_t> b, std::size_t at, double lsb) {
  return static_cast<double>(signedField(u(b, at, 2), 16)) * lsb;
}
RangeGainBias rangeGainBiasOf(std::span<const std::uint8_t> b) {
  return {signedAt(b, 0, 1e-5), signedAt(b, 2, 1.0 / 128.0) * kNmM};
}

Cat063Record recordOf(Cursor& c) {
  Cat063Record r;
  bool sensor = false, time = false;
  readRecord(c, kUap063, [&](int frn, std::span<const std::uint8_t> b) {
    switch (frn) {
      case 1:
        r.data_source = {b[0], b[1]};
        break;
      case 2:
        r.service = b[0];
        break;
      case 3:
        r.time_of_day_s = timeOfDayOf(c, b, "I063/030");
        time = true;
        break;
      case 4:
        r.sensor = {b[0], b[1]};
        sensor = true;
        break;
      case 5:
        r.connection = static_cast<Connection>(b[0] >> 6);
        r.psr_nogo = (b[0] & 0x20) != 0;
        r.ssr_nogo = (b[0] & 0x10) != 0;
        break;
      case 6:
        r.time_bias_s = static_cast<double>(signedField(u(b, 0, 2), 16)) * 1e-3;
        break;
      case 7:
        r.ssr_range = rangeGainBiasOf(b);
        break;
      case 8:
        r.ssr_azimuth_rad = signedAt(b, 0, kAngleLsbRad);
        break;
      case 9:
        r.psr_range = rangeGainBiasOf(b);
        break;
      case 10:
        r.psr_azimuth_rad = signedAt(b, 0, kAngleLsbRad);
        break;
      case 11:
        r.psr_elevation_rad = signedAt(b, 0, kAngleLsbRad);
        break;
      default:
        break;  // RE, SP: walked, not read
    }
  });
  // The mandatory items: without them a record says nothing about any sensor.
  if (!sensor) c.fail("I063/050 (the sensor) is missing");
  if (!time) c.fail("I063/030 (the time of message) is missing");
  return r;
}

}  // namespace

std::vector<Cat063Record> decodeCat063(std::span<const std::uint8_t> bytes,
                                       const std::string& source, std::int64_t* other_blocks) {
  std::vector<Cat063Record> out;
  std::int64_t others = 0;
  forEachBlock(bytes, source, [&](int cat, std::size_t pos, std::size_t len) {
    if (cat != 63) {
      ++others;
      return;
    }
    Cursor c(bytes, pos + 3, pos + len, source, cat);
    while (!c.done()) {
      c.nextRecord();
      out.push_back(recordOf(c));
    }
  });
  if (other_blocks) *other_blocks = others;
  return out;
}

namespace {

// Whether `v` rounds into a 16-bit two's complement field of `lsb` units.
bool fits16(double v, double lsb) {
  const double q = std::round(v / lsb);
  return std::isfinite(v) && q >= -32768.0 && q <= 32767.0;
}

}  // namespace

std::vector<Cat063Record> cat063Records(const Pipeline& pipeline, const BiasEstimate& e,
                                        const std::vector<AsterixSource>& sources,
                                        AsterixSource service, double time_of_day_s) {
  const Network& net = pipeline.network();
  std::vector<Cat063Record> out;
  for (std::size_t r = 0; r < net.sites.size() && r < sources.size(); ++r) {
    const RadarSite& site = net.sites[r];
    if (site.measures == Measures::kAtmosphere) continue;
    const RadarPrior prior = r < net.priors.size() ? net.priors[r] : RadarPrior{};
    Cat063Record rec;
    rec.data_source = service;
    rec.time_of_day_s = time_of_day_s;
    rec.sensor = sources[r];
    const bool three_d = site.measures == Measures::kRangeAzimuthElevation;
    // Component k's value when it is estimated, observable, applied and representable.
    int estimated = 0, sent = 0, observable = 0;
    auto value = [&](int k, double lsb) -> std::optional<double> {
      const std::size_t i = static_cast<std::size_t>(kBiasDim * static_cast<int>(r) + k);
      if (prior.reference || !prior.estimate[static_cast<std::size_t>(k)]) return std::nullopt;
      ++estimated;
      if (i >= e.observable.size() || !e.observable[i]) return std::nullopt;
      ++observable;
      double v = e.mean[static_cast<Eigen::Index>(i)];
      if (k == kAzimuth || (k == kElevation && three_d)) v = wrapAngle(v);
      if (!e.applied[i] || !fits16(v, lsb)) return std::nullopt;
      ++sent;
      return v;
    };
    const std::optional<double> range = value(kRange, kNmM / 128.0);
    const std::optional<double> gain = value(kRangeGain, 1e-5);
    const std::optional<double> azimuth = value(kAzimuth, kAngleLsbRad);
    const std::optional<double> elevation =
        three_d ? value(kElevation, kAngleLsbRad) : std::nullopt;
    const std::optional<double> clock = value(kTimeOffset, 1e-3);
    // I063/080 and /090 carry the gain and the bias together: sent when either is, the other
    // then zero (not estimated, or not sent and so taken as no correction).
    std::optional<RangeGainBias> rg;
    if (range || gain) rg = RangeGainBias{gain.value_or(0.0), range.value_or(0.0)};
    if (three_d) {
      rec.psr_range = rg;
      rec.psr_azimuth_rad = azimuth;
      rec.psr_elevation_rad = elevation;
    } else {
      rec.ssr_range = rg;
      rec.ssr_azimuth_rad = azimuth;
    }
    rec.time_bias_s = clock;
    rec.connection = observable == 0 && estimated > 0 ? Connection::kInitialization
                     : sent < estimated               ? Connection::kDegraded
                                                      : Connection::kOperational;
    out.push_back(rec);
  }
  return out;
}

}  // namespace radreg::pipeline::asterix
