#include "radreg/engine/solver.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/prior.hpp"

namespace radreg {

void ObservabilityOptions::validate() const {
  auto bad = [](const char* field, double v, const char* what) {
    std::ostringstream os;
    os << what << ", got " << v;
    throw InputError(std::string("observability.") + field, os.str());
  };
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0))
    bad("rank_tolerance", rank_tolerance, "must be in (0, 1)");
  if (!(min_information >= 0.0 && std::isfinite(min_information)))
    bad("min_information", min_information, "must be finite and >= 0");
  if (!(max_sigma_over_noise > 0.0))
    bad("max_sigma_over_noise", max_sigma_over_noise, "must be > 0");
  if (!(min_significance >= 0.0 && std::isfinite(min_significance)))
    bad("min_significance", min_significance, "must be finite and >= 0");
}

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::kNoData:
      return "no-data";
    case SolveStatus::kUnobservable:
      return "unobservable";
    case SolveStatus::kPartiallyObservable:
      return "partially-observable";
    case SolveStatus::kObservable:
      return "observable";
    case SolveStatus::kDiverged:
      return "diverged";
  }
  return "unknown";
}

BiasVec BiasEstimate::radarBias(RadarIndex r) const {
  return mean.segment<kBiasDim>(biasOffset(r));
}

BiasVec BiasEstimate::appliedBias(RadarIndex r) const {
  BiasVec b = radarBias(r);
  for (int k = 0; k < kBiasDim; ++k)
    if (!applied[biasOffset(r) + k]) b[k] = 0.0;
  return b;
}

std::string BiasEstimate::briefReport() const {
  int n_applied = 0, n_observable = 0;
  for (std::size_t i = 0; i < applied.size(); ++i) {
    n_applied += applied[i] ? 1 : 0;
    n_observable += observable[i] ? 1 : 0;
  }
  std::ostringstream os;
  os << toString(status) << ", rank " << rank << "/" << mean.size() << ", condition ";
  if (std::isfinite(condition))
    os << condition;
  else
    os << "inf";
  os << ", " << n_observable << " components observable, " << n_applied << " applied";
  return os.str();
}

namespace {

// Eq. 8 on a system already reduced to its free components; `scale` holds their sensor sigmas.
BiasEstimate solveScaled(const MatX& Y, const VecX& y, const VecX& scale,
                         const ObservabilityOptions& options) {
  const auto n = static_cast<int>(y.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  BiasEstimate est;
  est.mean = VecX::Zero(n);
  est.covariance = MatX::Zero(n, n);
  est.sigma = VecX::Constant(n, kInf);
  est.observable.assign(n, false);
  est.applied.assign(n, false);
  est.condition = kInf;
  if (n == 0) {
    est.status = SolveStatus::kObservable;
    est.condition = 1.0;
    return est;
  }
  const MatX Yn = scale.asDiagonal() * Y * scale.asDiagonal();
  const VecX yn = scale.cwiseProduct(y);
  Eigen::SelfAdjointEigenSolver<MatX> eig(Yn);
  const VecX& lambda = eig.eigenvalues();  // ascending
  const double lmax = lambda[n - 1];
  if (!(lmax > options.min_information) || !std::isfinite(lmax)) return est;

  const double cutoff = std::max(options.rank_tolerance * lmax, options.min_information);
  int first = 0;
  while (first < n && lambda[first] <= cutoff) ++first;
  est.rank = n - first;
  const MatX V = eig.eigenvectors().rightCols(est.rank);
  const MatX Pn = V * lambda.tail(est.rank).cwiseInverse().asDiagonal() * V.transpose();
  if (first == 0) est.condition = lmax / lambda[0];
  est.mean = scale.cwiseProduct(Pn * yn);
  est.covariance = scale.asDiagonal() * Pn * scale.asDiagonal();
  // A component is observable when its unit vector has no projection on the null space.
  const MatX Vnull = eig.eigenvectors().leftCols(first);
  int n_obs = 0;
  for (int i = 0; i < n; ++i) {
    const double leak = first > 0 ? Vnull.row(i).squaredNorm() : 0.0;
    if (leak > 1e-6) continue;
    est.observable[i] = true;
    ++n_obs;
    est.sigma[i] = std::sqrt(est.covariance(i, i));
    // Eq. 9: apply only a correction that is both precise and significant.
    const bool precise = est.sigma[i] <= options.max_sigma_over_noise * scale[i];
    const bool significant = std::abs(est.mean[i]) >= options.min_significance * est.sigma[i];
    est.applied[i] = precise && significant;
  }
  est.status = n_obs == n   ? SolveStatus::kObservable
               : n_obs == 0 ? SolveStatus::kUnobservable
                            : SolveStatus::kPartiallyObservable;
  return est;
}

// An azimuth bias and the same plus 2 pi describe one radar (eq. 1 wraps the azimuth): each is
// reported, compared and applied in (-pi, pi].
void wrapAzimuths(VecX& b) {
  for (int i = kAzimuth; i < b.size(); i += kBiasDim) b[i] = wrapAngle(b[i]);
}

}  // namespace

BiasVec biasScale(const Vec3& noise_sigma) {
  BiasVec s;
  s << noise_sigma, noise_sigma[kRange] / kRangeGainScaleM,
      noise_sigma[kRange] / kTimeOffsetScaleMps;
  return s;
}

VecX noiseScale(const std::vector<RadarSite>& sites) {
  VecX scale(kBiasDim * static_cast<int>(sites.size()));
  for (std::size_t r = 0; r < sites.size(); ++r)
    scale.segment<kBiasDim>(biasOffset(static_cast<RadarIndex>(r))) = biasScale(sites[r]);
  return scale;
}

BiasEstimate solveBias(const BiasInformation& info, const std::vector<RadarSite>& sites,
                       const ObservabilityOptions& options) {
  return solveBias(info, sites, referenceMask({}, info.dim()), options);
}

BiasEstimate solveBias(const BiasInformation& info, const std::vector<RadarSite>& sites,
                       const std::vector<bool>& fixed, const ObservabilityOptions& options) {
  const int n = info.dim();
  if (static_cast<int>(fixed.size()) != n)
    throw InputError("fixed", "must have one flag per bias component (" + std::to_string(n) +
                                  "), got " + std::to_string(fixed.size()));
  if (static_cast<int>(sites.size()) != info.numRadars())
    throw InputError("sites", "the information covers " + std::to_string(info.numRadars()) +
                                  " radars, got " + std::to_string(sites.size()) + " sites");
  std::vector<int> free;
  for (int i = 0; i < n; ++i)
    if (!fixed[i]) free.push_back(i);
  const auto m = static_cast<int>(free.size());
  const VecX scale = noiseScale(sites);
  MatX Y(m, m);
  VecX y(m), s(m);
  for (int a = 0; a < m; ++a) {
    y[a] = info.y[free[a]];  // fixed components are zero: no Y_fk * b_k term
    s[a] = scale[free[a]];
    for (int b = 0; b < m; ++b) Y(a, b) = info.Y(free[a], free[b]);
  }
  const BiasEstimate sub = solveScaled(Y, y, s, options);
  BiasEstimate est;
  est.mean = VecX::Zero(n);
  est.covariance = MatX::Zero(n, n);
  est.sigma = VecX::Zero(n);
  est.observable.assign(n, true);
  est.applied.assign(n, false);
  est.rank = sub.rank + (n - m);
  est.condition = sub.condition;
  for (int a = 0; a < m; ++a) {
    est.mean[free[a]] = sub.mean[a];
    est.sigma[free[a]] = sub.sigma[a];
    est.observable[free[a]] = sub.observable[a];
    est.applied[free[a]] = sub.applied[a];
    for (int b = 0; b < m; ++b) est.covariance(free[a], free[b]) = sub.covariance(a, b);
  }
  wrapAzimuths(est.mean);
  if (m > 0 && sub.rank == 0) {
    est.status = SolveStatus::kNoData;
  } else {
    // Over the free components: a fixed one is known, not observed.
    const int n_obs =
        m > 0 ? static_cast<int>(std::count(sub.observable.begin(), sub.observable.end(), true))
              : 0;
    est.status = n_obs == m   ? SolveStatus::kObservable
                 : n_obs == 0 ? SolveStatus::kUnobservable
                              : SolveStatus::kPartiallyObservable;
  }
  return est;
}

}  // namespace radreg
