// Mergeable information on the network-wide bias vector (docs/model.md, eq. 6).
#pragma once

#include <cstdint>

#include "radreg/engine/types.hpp"

namespace radreg {

/// Offset of radar i's bias block in the network-wide bias vector.
inline int biasOffset(RadarIndex radar) { return kBiasDim * radar; }

/// The biases of radars `a` and `b` out of a network-wide bias vector, stacked [b_a; b_b].
inline Vec6 pairBiases(const VecX& b, RadarIndex a, RadarIndex r) {
  Vec6 out;
  out << b.segment<kBiasDim>(biasOffset(a)), b.segment<kBiasDim>(biasOffset(r));
  return out;
}

/// Information `Y` and information vector `y` over the biases of `numRadars()` radars, in the
/// absolute form y = sum H' W (r + H b_lin), so that b = Y^-1 y (eq. 6). Contributions of
/// independent data add exactly, in any grouping.
struct BiasInformation {
  MatX Y;
  VecX y;
  std::int64_t measurements = 0;  ///< Scalar-triple pseudo-measurements that went in.

  BiasInformation() = default;
  explicit BiasInformation(int num_radars);

  int numRadars() const { return static_cast<int>(y.size()) / kBiasDim; }
  int dim() const { return static_cast<int>(y.size()); }

  /// Adds `other`, which must cover the same radars.
  void merge(const BiasInformation& other);
};

}  // namespace radreg
