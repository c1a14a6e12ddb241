// Mergeable information on the network-wide bias vector (docs/model.md, eq. 6).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radreg/engine/parallel.hpp"
#include "radreg/engine/types.hpp"

namespace radreg {

/// Offset of radar i's bias block in the network-wide bias vector.
inline int biasOffset(RadarIndex radar) { return kBiasDim * radar; }

/// The biases of radars `a` and `b` out of a network-wide bias vector, stacked [b_a; b_b].
inline PairVec pairBiases(const VecX& b, RadarIndex a, RadarIndex r) {
  PairVec out;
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

/// Information over the biases of `radars` (sorted, distinct), block i for radars[i].
struct LocalInformation {
  std::vector<RadarIndex> radars;
  MatX Y;
  VecX y;
  std::int64_t measurements = 0;
  /// The data's cost at zero bias in the absolute form, sum of u' W u after the targets'
  /// positions are eliminated (docs/model.md eq. 33c): with Y and y it gives the residual
  /// chi-square at any bias, cost - 2 b'y + b'Y b. NaN when not known (a state saved
  /// without it): no residual test then.
  double cost = 0.0;
  /// The scalar residuals' degrees of freedom that went in (3 per pseudo-measurement, 3k - 3
  /// per target-scan of k reports, 3 more with a reference position).
  std::int64_t residual_dof = 0;
};

/// eq. 33c: the data's residual chi-square of `units` at the biases `b` (all radars),
/// summed unit by unit, and its degrees of freedom before the estimated parameters are taken
/// off. The chi-square is NaN when a unit's cost is not known.
struct ResidualSum {
  double chi2 = 0.0;
  std::int64_t dof = 0;
};
ResidualSum residualChi2(const LocalInformation& unit, const VecX& b);

/// The same information as BiasInformation, kept as its non-zero kBiasDim x kBiasDim blocks row by
/// row. A network's radars see few others, so the dense matrix is mostly zeros: adding a scan and
/// building the sparse solve touch only the blocks that exist, and the dense form is made on
/// demand.
class BlockInformation {
 public:
  /// Row `r` of the block matrix: its non-zero block columns (sorted) and blocks.
  struct Row {
    std::vector<RadarIndex> cols;
    std::vector<MatB> blocks;
  };

  BlockInformation() = default;
  explicit BlockInformation(int num_radars);

  int numRadars() const { return static_cast<int>(rows_.size()); }
  int dim() const { return kBiasDim * numRadars(); }
  const Row& row(RadarIndex r) const { return rows_[static_cast<std::size_t>(r)]; }
  const VecX& y() const { return y_; }
  std::int64_t measurements() const { return measurements_; }
  /// Bumped whenever a block is created: the sparsity pattern changed.
  std::uint64_t patternVersion() const { return pattern_version_; }

  /// Adds `sign` times `units` (-1 takes them out again). Rows are independent tasks on
  /// `parallel`; each row sums its blocks in unit order, so the bits do not depend on the
  /// schedule.
  void add(const std::vector<LocalInformation>& units, double sign,
           const Parallel& parallel = serialParallel());
  /// The same over pointers to the units.
  void add(const std::vector<const LocalInformation*>& units, double sign,
           const Parallel& parallel = serialParallel());
  /// Sets the information to the sum of `units` (in that order), keeping the block pattern,
  /// which only grows.
  void assign(const std::vector<const LocalInformation*>& units,
              const Parallel& parallel = serialParallel());
  /// sum_i Y_ii scale_i^2: the information's size in sensor units.
  double normalizedTrace(const VecX& scale) const;
  /// The dense form.
  BiasInformation dense() const;

 private:
  std::vector<Row> rows_;
  VecX y_;
  std::int64_t measurements_ = 0;
  std::uint64_t pattern_version_ = 0;
  std::vector<std::uint32_t> entry_start_;                        // scratch of add()
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries_;  // (unit, position)
};

/// Checks of data that come from outside (a saved state): each throws InputError naming
/// `field` when the sizes are not as given, an entry is not finite, a radar index is outside
/// [0, num_radars) or radars are not sorted and distinct, or an information matrix is not
/// symmetric.
void checkVector(const std::string& field, const VecX& v, int size);
void checkMatrix(const std::string& field, const MatX& m, int rows, int cols);
/// Symmetric to round-off (1e-9 of its largest entry).
void checkSymmetric(const std::string& field, const MatX& m);
/// Radar indices of a network of `num_radars`, sorted and distinct.
void checkRadarList(const std::string& field, const std::vector<RadarIndex>& radars,
                    int num_radars);
/// The checks of a restored information (sizes, finite, symmetric, positive semi-definite on
/// the scale `scale`: the network's noiseScale, radar-major).
void checkLocalInformation(const std::string& field, const LocalInformation& li, int num_radars,
                           const VecX& scale);
void checkBiasInformation(const std::string& field, const BiasInformation& info, int num_radars,
                          const VecX& scale);
/// Throws InputError naming `field` unless the symmetric `Y`, normalised by `scale` (eq. 8), is
/// positive semi-definite beyond round-off: a diagonal below -1e-6, or an eigenvalue below
/// -max(1e-6, 1e-9 x the largest).
void checkSemiDefinite(const std::string& field, const MatX& Y, const VecX& scale);

/// sum over `units` of sum_i Y_ii scale_i^2, as BlockInformation::normalizedTrace would read
/// after adding them.
double normalizedTrace(const std::vector<LocalInformation>& units, const VecX& scale);

}  // namespace radreg
