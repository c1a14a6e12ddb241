// ASTERIX CAT063 (sensor status, ed. 1.6): how a registration service tells a tracker the
// biases of its radars (docs/asterix.md, "CAT063"). One record per radar: I063/050 names the
// radar, I063/060 its status, and each estimated and applied bias goes in its item. A component
// that is not applied (unobservable, withheld by the network checks, diverged) is left out,
// never sent as a value, and the status says the sensor is degraded.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "radreg/engine/information.hpp"
#include "radreg/pipeline/asterix_source.hpp"
#include "radreg/pipeline/pipeline.hpp"

namespace radreg::pipeline::asterix {

/// I063/080 and I063/090: corrected range = (measured - bias) / (1 + gain), the engine's own
/// model (types.hpp, kRangeGain).
struct RangeGainBias {
  double gain = 0.0;    ///< dimensionless, LSB 1e-5
  double bias_m = 0.0;  ///< LSB 1/128 NM (14.5 m)
};

/// I063/060's first octet: CON and the technologies' NOGO bits.
enum class Connection : std::uint8_t {
  kOperational = 0,
  kDegraded = 1,        ///< some estimated component is not applied
  kInitialization = 2,  ///< nothing observable yet
  kNotConnected = 3,
};

struct Cat063Record {
  AsterixSource data_source;                         ///< I063/010: the registration service
  std::optional<std::uint8_t> service;               ///< I063/015
  double time_of_day_s = 0.0;                        ///< I063/030, 1/128 s
  AsterixSource sensor;                              ///< I063/050: the radar
  Connection connection = Connection::kOperational;  ///< I063/060 CON
  bool psr_nogo = false, ssr_nogo = false;           ///< I063/060 PSR, SSR
  std::optional<double> time_bias_s;                 ///< I063/070, LSB 1 ms
  std::optional<RangeGainBias> ssr_range;            ///< I063/080
  std::optional<double> ssr_azimuth_rad;             ///< I063/081, LSB 360/2^16 deg
  std::optional<RangeGainBias> psr_range;            ///< I063/090
  std::optional<double> psr_azimuth_rad;             ///< I063/091
  std::optional<double> psr_elevation_rad;           ///< I063/092
};

/// Data blocks of CAT063 holding `records`, values rounded to the format's resolution. A value
/// the format cannot carry (a range bias past 256 NM, a gain past 0.32767, an angle past 180
/// deg) throws InputError naming the item and the value.
std::vector<std::uint8_t> encodeCat063(std::span<const Cat063Record> records);

/// The CAT063 records of a raw concatenation of data blocks; blocks of other categories are
/// skipped and counted in `other_blocks`. Throws InputError naming `source`, the byte, the
/// record and the item of the first malformed one.
std::vector<Cat063Record> decodeCat063(std::span<const std::uint8_t> bytes,
                                       const std::string& source,
                                       std::int64_t* other_blocks = nullptr);

/// Every radar of `pipeline` with a SAC/SIC in `sources` as one record of the estimate `e` at
/// `time_of_day_s` (`e` as applied: Pipeline::withheld of the estimate and its diagnostics). A
/// 3-D radar's biases go in the PSR items (I063/090 .. 092), a 2-D radar's in the SSR items
/// (its third component, a height, has none), the time offset in I063/070. Only components
/// estimated, observable and applied are sent; a value the format cannot carry is left out as
/// well. The status is degraded when an estimated component is left out, initialization when
/// none is observable yet.
std::vector<Cat063Record> cat063Records(const Pipeline& pipeline, const BiasEstimate& e,
                                        const std::vector<AsterixSource>& sources,
                                        AsterixSource service, double time_of_day_s);

}  // namespace radreg::pipeline::asterix
