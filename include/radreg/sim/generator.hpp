// Synthetic large networks for benchmarks and scaling studies.
#pragma once

#include <optional>

#include <cstdint>

#include "radreg/pipeline/geodesy.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

struct GridOptions {
  int radars = 16;               ///< Placed on a near-square grid (rows of ceil(sqrt(radars))).
  int targets = 500;             ///< Uniform over the grid's area plus a coverage margin.
  double spacing_m = 100000.0;   ///< Between neighbouring radars. Default 100 km.
  double coverage_m = 150000.0;  ///< max_range_m of every radar. Default 150 km.
  double period_s = 4.0;
  double duration_s = 40.0;
  double bias_sigma_scale = 1.0;  ///< True biases ~ N(0, (scale * noise sigma)^2).
  std::uint64_t seed = 1;
  /// Set: the same layout on the WGS-84 ellipsoid, the grid's first radar at this point (at
  /// height 0), every radar in its own tangent plane, targets on great circles at their
  /// height. Unset (default): one flat frame.
  std::optional<pipeline::Geodetic> wgs84_origin;
  /// Throws InputError naming the bad option.
  void validate() const;
};

/// A grid of radars (sigma 50 m, 0.3 deg, 0.3 deg; random biases) and random straight-line
/// targets (100-300 m/s, 1-12 km altitude), reproducible from `seed`.
Scenario gridScenario(const GridOptions& options);

}  // namespace radreg::sim
