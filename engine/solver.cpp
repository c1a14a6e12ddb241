#include "radreg/engine/solver.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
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
  return solveBias(info, sites, fixed, std::vector<int>(sites.size(), 0), options,
                   serialParallel());
}

std::vector<int> coupledGroups(const BiasInformation& info, std::vector<int> group_of) {
  const int m = info.numRadars();
  assert(static_cast<int>(group_of.size()) == m);
  // Union-find over the groups, joined wherever a block between two of them is not zero.
  int groups = 0;
  for (const int g : group_of) groups = std::max(groups, g + 1);
  std::vector<int> parent(static_cast<std::size_t>(groups));
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int g) {
    while (parent[g] != g) g = parent[g] = parent[parent[g]];
    return g;
  };
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b) {
      const int ga = root(group_of[a]), gb = root(group_of[b]);
      if (ga != gb &&
          info.Y.block<kBiasDim, kBiasDim>(biasOffset(a), biasOffset(b)).cwiseAbs().maxCoeff() >
              0.0)
        parent[std::max(ga, gb)] = std::min(ga, gb);
    }
  // Renumbered in the order of their first radar.
  std::vector<int> number(static_cast<std::size_t>(groups), -1);
  int next = 0;
  for (int& g : group_of) {
    int& k = number[root(g)];
    if (k < 0) k = next++;
    g = k;
  }
  return group_of;
}

BiasEstimate solveBias(const BiasInformation& info, const std::vector<RadarSite>& sites,
                       const std::vector<bool>& fixed, const std::vector<int>& group_of,
                       const ObservabilityOptions& options, const Parallel& parallel) {
  const int n = info.dim();
  if (static_cast<int>(fixed.size()) != n)
    throw InputError("fixed", "must have one flag per bias component (" + std::to_string(n) +
                                  "), got " + std::to_string(fixed.size()));
  if (static_cast<int>(sites.size()) != info.numRadars())
    throw InputError("sites", "the information covers " + std::to_string(info.numRadars()) +
                                  " radars, got " + std::to_string(sites.size()) + " sites");
  if (group_of.size() != sites.size())
    throw InputError("groups", "must have one group per radar (" + std::to_string(sites.size()) +
                                   "), got " + std::to_string(group_of.size()));
  int groups = 0;
  for (const int g : group_of) {
    if (g < 0) throw InputError("groups", "must be >= 0, got " + std::to_string(g));
    groups = std::max(groups, g + 1);
  }
  // Each group's free components, in component order.
  std::vector<std::vector<int>> free(static_cast<std::size_t>(groups));
  for (int i = 0; i < n; ++i)
    if (!fixed[i]) free[static_cast<std::size_t>(group_of[i / kBiasDim])].push_back(i);
  const VecX scale = noiseScale(sites);
  std::vector<BiasEstimate> subs(free.size());  // pre-sized, written by index
  parallel.forRange(free.size(), 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t g = begin; g < end; ++g) {
      const std::vector<int>& f = free[g];
      const auto m = static_cast<int>(f.size());
      MatX Y(m, m);
      VecX y(m), s(m);
      for (int a = 0; a < m; ++a) {
        y[a] = info.y[f[a]];  // fixed components are zero: no Y_fk * b_k term
        s[a] = scale[f[a]];
        for (int b = 0; b < m; ++b) Y(a, b) = info.Y(f[a], f[b]);
      }
      subs[g] = solveScaled(Y, y, s, options);
    }
  });
  BiasEstimate est;
  est.mean = VecX::Zero(n);
  est.covariance = MatX::Zero(n, n);
  est.sigma = VecX::Zero(n);
  est.observable.assign(n, true);
  est.applied.assign(n, false);
  // Rank and observability over the free components (a fixed one is known, not observed); the
  // condition is the worst group's.
  int m = 0, sub_rank = 0, n_obs = 0;
  double condition = -1.0;
  for (std::size_t g = 0; g < free.size(); ++g) {
    const std::vector<int>& f = free[g];
    const BiasEstimate& sub = subs[g];
    m += static_cast<int>(f.size());
    sub_rank += sub.rank;
    if (!f.empty()) condition = std::max(condition, sub.condition);
    for (std::size_t a = 0; a < f.size(); ++a) {
      est.mean[f[a]] = sub.mean[static_cast<Eigen::Index>(a)];
      est.sigma[f[a]] = sub.sigma[static_cast<Eigen::Index>(a)];
      est.observable[f[a]] = sub.observable[a];
      est.applied[f[a]] = sub.applied[a];
      n_obs += sub.observable[a] ? 1 : 0;
      for (std::size_t b = 0; b < f.size(); ++b)
        est.covariance(f[a], f[b]) =
            sub.covariance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
    }
  }
  est.rank = sub_rank + (n - m);
  est.condition = condition < 0.0 ? 1.0 : condition;
  wrapAzimuths(est.mean);
  if (m > 0 && sub_rank == 0)
    est.status = SolveStatus::kNoData;
  else
    est.status = n_obs == m   ? SolveStatus::kObservable
                 : n_obs == 0 ? SolveStatus::kUnobservable
                              : SolveStatus::kPartiallyObservable;
  return est;
}

}  // namespace radreg
