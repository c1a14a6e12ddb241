#include "radreg/engine/information.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "radreg/engine/error.hpp"

namespace radreg {

BiasInformation::BiasInformation(int num_radars)
    : Y(MatX::Zero(kBiasDim * num_radars, kBiasDim * num_radars)),
      y(VecX::Zero(kBiasDim * num_radars)) {}

void BiasInformation::merge(const BiasInformation& other) {
  if (other.dim() != dim())
    throw InputError("information", "cannot merge information of dimension " +
                                        std::to_string(other.dim()) + " into " +
                                        std::to_string(dim()));
  Y += other.Y;
  y += other.y;
  measurements += other.measurements;
}

void checkVector(const std::string& field, const VecX& v, int size) {
  if (v.size() != size)
    throw InputError(
        field, "must have " + std::to_string(size) + " values, got " + std::to_string(v.size()));
  if (!v.allFinite()) throw InputError(field, "must be finite");
}

void checkMatrix(const std::string& field, const MatX& m, int rows, int cols) {
  if (m.rows() != rows || m.cols() != cols)
    throw InputError(field, "must be " + std::to_string(rows) + " x " + std::to_string(cols) +
                                ", got " + std::to_string(m.rows()) + " x " +
                                std::to_string(m.cols()));
  if (!m.allFinite()) throw InputError(field, "must be finite");
}

void checkSymmetric(const std::string& field, const MatX& Y) {
  const double scale = Y.cwiseAbs().maxCoeff();
  if (Y.size() > 0 && (Y - Y.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    throw InputError(field, "must be symmetric");
}

void checkRadarList(const std::string& field, const std::vector<RadarIndex>& radars,
                    int num_radars) {
  for (std::size_t i = 0; i < radars.size(); ++i) {
    const RadarIndex r = radars[i];
    if (r < 0 || r >= num_radars)
      throw InputError(field, "radar index " + std::to_string(r) + " is outside the network (" +
                                  std::to_string(num_radars) + " radars)");
    if (i > 0 && r <= radars[i - 1]) throw InputError(field, "must be sorted and distinct");
  }
}

void checkSemiDefinite(const std::string& field, const MatX& Y, const VecX& scale) {
  // An information is positive semi-definite: a negative diagonal or eigenvalue is no
  // information any data could give (a saved state edited or corrupted). Checked on the
  // noise-normalised matrix (eq. 8), where the solver's own threshold (min_information,
  // 1e-4) tells information from round-off: what is negative beyond 1e-6 there, or beyond
  // 1e-9 of the largest eigenvalue, is refused.
  const MatX Yn = scale.asDiagonal() * Y * scale.asDiagonal();
  for (Eigen::Index i = 0; i < Yn.rows(); ++i)
    if (Yn(i, i) < -1e-6)
      throw InputError(field, "is not an information: its diagonal entry " + std::to_string(i) +
                                  " is negative (" + std::to_string(Y(i, i)) + ")");
  if (Yn.rows() == 0 || Yn.cwiseAbs().maxCoeff() == 0.0) return;
  const Eigen::SelfAdjointEigenSolver<MatX> es(Yn, Eigen::EigenvaluesOnly);
  const double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
  if (es.info() != Eigen::Success || lo < -std::max(1e-6, 1e-9 * hi))
    throw InputError(field, "is not an information: it is indefinite (eigenvalue " +
                                std::to_string(lo) + " on the sensors' scale, largest " +
                                std::to_string(hi) + ")");
}

void checkLocalInformation(const std::string& field, const LocalInformation& li, int num_radars,
                           const VecX& scale) {
  if (li.radars.empty()) throw InputError(field + ".radars", "must name at least one radar");
  checkRadarList(field + ".radars", li.radars, num_radars);
  const int d = kBiasDim * static_cast<int>(li.radars.size());
  checkMatrix(field + ".Y", li.Y, d, d);
  checkSymmetric(field + ".Y", li.Y);
  VecX local(d);
  for (std::size_t k = 0; k < li.radars.size(); ++k)
    local.segment<kBiasDim>(kBiasDim * static_cast<int>(k)) =
        scale.segment<kBiasDim>(biasOffset(li.radars[k]));
  checkSemiDefinite(field + ".Y", li.Y, local);
  checkVector(field + ".y", li.y, d);
  if (li.measurements < 0)
    throw InputError(field + ".measurements",
                     "must be >= 0, got " + std::to_string(li.measurements));
  if (std::isinf(li.cost))
    throw InputError(field + ".cost",
                     "must be finite (or not given), got " + std::to_string(li.cost));
  if (li.residual_dof < 0)
    throw InputError(field + ".residual_dof",
                     "must be >= 0, got " + std::to_string(li.residual_dof));
}

void checkBiasInformation(const std::string& field, const BiasInformation& info, int num_radars,
                          const VecX& scale) {
  const int d = kBiasDim * num_radars;
  checkMatrix(field + ".Y", info.Y, d, d);
  checkSymmetric(field + ".Y", info.Y);
  checkSemiDefinite(field + ".Y", info.Y, scale);
  checkVector(field + ".y", info.y, d);
  if (info.measurements < 0)
    throw InputError(field + ".measurements",
                     "must be >= 0, got " + std::to_string(info.measurements));
}

}  // namespace radreg

namespace radreg {

BlockInformation::BlockInformation(int num_radars)
    : rows_(static_cast<std::size_t>(num_radars)), y_(VecX::Zero(kBiasDim * num_radars)) {}

void BlockInformation::add(const std::vector<LocalInformation>& units, double sign,
                           const Parallel& parallel) {
  std::vector<const LocalInformation*> ptrs(units.size());
  for (std::size_t u = 0; u < units.size(); ++u) ptrs[u] = &units[u];
  add(ptrs, sign, parallel);
}

void BlockInformation::assign(const std::vector<const LocalInformation*>& units,
                              const Parallel& parallel) {
  for (Row& row : rows_)
    for (MatB& b : row.blocks) b.setZero();
  y_.setZero();
  measurements_ = 0;
  add(units, 1.0, parallel);
}

void BlockInformation::add(const std::vector<const LocalInformation*>& units, double sign,
                           const Parallel& parallel) {
  // (unit, position) entries bucketed by radar, in unit order within a radar (counting sort).
  const std::size_t m = rows_.size();
  entry_start_.assign(m + 1, 0);
  for (const LocalInformation* u : units)
    for (RadarIndex r : u->radars) ++entry_start_[static_cast<std::size_t>(r) + 1];
  for (std::size_t r = 0; r < m; ++r) entry_start_[r + 1] += entry_start_[r];
  entries_.resize(entry_start_[m]);
  std::vector<std::uint32_t> next(entry_start_.begin(), entry_start_.end() - 1);
  for (std::size_t u = 0; u < units.size(); ++u)
    for (std::size_t i = 0; i < units[u]->radars.size(); ++i)
      entries_[next[static_cast<std::size_t>(units[u]->radars[i])]++] = {
          static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(i)};
  std::vector<char> created(m, 0);
  parallel.forRange(m, 8, [&](std::size_t begin, std::size_t end) {
    for (std::size_t r = begin; r < end; ++r) {
      Row& row = rows_[r];
      const int oi = biasOffset(static_cast<RadarIndex>(r));
      for (std::uint32_t e = entry_start_[r]; e < entry_start_[r + 1]; ++e) {
        const LocalInformation& li = *units[entries_[e].first];
        const int i = static_cast<int>(entries_[e].second);
        y_.segment<kBiasDim>(oi) += sign * li.y.segment<kBiasDim>(kBiasDim * i);
        for (std::size_t j = 0; j < li.radars.size(); ++j) {
          auto it = std::lower_bound(row.cols.begin(), row.cols.end(), li.radars[j]);
          const auto pos = static_cast<std::size_t>(it - row.cols.begin());
          if (it == row.cols.end() || *it != li.radars[j]) {
            row.cols.insert(it, li.radars[j]);
            row.blocks.insert(row.blocks.begin() + static_cast<std::ptrdiff_t>(pos), MatB::Zero());
            created[r] = 1;
          }
          row.blocks[pos] +=
              sign * li.Y.block<kBiasDim, kBiasDim>(kBiasDim * i, kBiasDim * static_cast<int>(j));
        }
      }
    }
  });
  if (std::find(created.begin(), created.end(), 1) != created.end()) ++pattern_version_;
  for (const LocalInformation* u : units)
    measurements_ += sign > 0 ? u->measurements : -u->measurements;
}

double BlockInformation::normalizedTrace(const VecX& scale) const {
  double trace = 0.0;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const auto it = std::lower_bound(row.cols.begin(), row.cols.end(), static_cast<RadarIndex>(r));
    if (it == row.cols.end() || *it != static_cast<RadarIndex>(r)) continue;
    const MatB& d = row.blocks[static_cast<std::size_t>(it - row.cols.begin())];
    const int o = biasOffset(static_cast<RadarIndex>(r));
    for (int k = 0; k < kBiasDim; ++k) trace += d(k, k) * scale[o + k] * scale[o + k];
  }
  return trace;
}

BiasInformation BlockInformation::dense() const {
  BiasInformation out(numRadars());
  for (std::size_t r = 0; r < rows_.size(); ++r)
    for (std::size_t b = 0; b < rows_[r].cols.size(); ++b)
      out.Y.block<kBiasDim, kBiasDim>(biasOffset(static_cast<RadarIndex>(r)),
                                      biasOffset(rows_[r].cols[b])) = rows_[r].blocks[b];
  out.y = y_;
  out.measurements = measurements_;
  return out;
}

ResidualSum residualChi2(const LocalInformation& unit, const VecX& b) {
  const int k = static_cast<int>(unit.radars.size());
  VecX bu(kBiasDim * k);
  for (int i = 0; i < k; ++i)
    bu.segment<kBiasDim>(kBiasDim * i) = b.segment<kBiasDim>(biasOffset(unit.radars[i]));
  // eq. 33c: cost - 2 b'y + b'Y b, each unit apart so that the terms stay of the unit's size.
  const double chi2 = unit.cost - 2.0 * bu.dot(unit.y) + bu.dot(unit.Y * bu);
  return {chi2, unit.residual_dof};
}

double normalizedTrace(const std::vector<LocalInformation>& units, const VecX& scale) {
  double trace = 0.0;
  for (const LocalInformation& u : units)
    for (std::size_t i = 0; i < u.radars.size(); ++i) {
      const int o = biasOffset(u.radars[i]), l = kBiasDim * static_cast<int>(i);
      for (int k = 0; k < kBiasDim; ++k) trace += u.Y(l + k, l + k) * scale[o + k] * scale[o + k];
    }
  return trace;
}

}  // namespace radreg
