#include "radreg/engine/network_estimator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "radreg/engine/error.hpp"
#include "radreg/engine/information.hpp"

namespace radreg {

std::vector<TargetScan> groupTargetScans(const Scan& scan, std::size_t num_radars,
                                         IntakeCounts& intake, GroupingBuffer& order,
                                         const std::function<void(GroupingBuffer&)>& sort) {
  order.clear();
  for (std::size_t i = 0; i < scan.reports.size(); ++i) {
    const Report& rep = scan.reports[i];
    ++intake.received;
    if (rep.radar < 0 || static_cast<std::size_t>(rep.radar) >= num_radars) {
      ++intake.rejected_unknown_radar;
    } else if (!rep.polar.allFinite() || !(rep.polar[kRange] > 0.0)) {
      ++intake.rejected_invalid;
    } else {
      // Packed so that the sort compares plain integers: by target, then radar, then index.
      order.emplace_back(rep.target, (static_cast<std::uint64_t>(rep.radar) << 32) | i);
    }
  }
  if (sort) {
    sort(order);
  } else {
    std::sort(order.begin(), order.end());
  }
  auto index = [](std::uint64_t packed) {
    return static_cast<std::size_t>(packed & 0xffffffffULL);
  };
  auto radar = [](std::uint64_t packed) { return packed >> 32; };
  auto reference_of = [&](std::uint64_t target) -> std::optional<ReferencePosition> {
    for (const ReferenceReport& r : scan.references)
      if (r.target == target && r.position.allFinite() && r.sigma_m > 0.0)
        return ReferencePosition{r.position, r.sigma_m};
    return std::nullopt;
  };
  std::vector<TargetScan> out;
  for (std::size_t g = 0; g < order.size();) {
    std::size_t end = g;
    bool duplicate = false;
    while (end < order.size() && order[end].first == order[g].first) {
      if (end > g && radar(order[end].second) == radar(order[end - 1].second)) duplicate = true;
      ++end;
    }
    const auto size = static_cast<std::int64_t>(end - g);
    if (duplicate) {
      intake.rejected_duplicate += size;  // ambiguous: which report is the target?
    } else {
      TargetScan ts;
      ts.target = order[g].first;
      if (!scan.references.empty()) ts.reference = reference_of(ts.target);
      if (size >= 2 || ts.reference) {
        ts.reports.reserve(end - g);
        for (std::size_t i = g; i < end; ++i)
          ts.reports.push_back(&scan.reports[index(order[i].second)]);
        intake.used += size;
        out.push_back(std::move(ts));
      } else {
        intake.rejected_unpaired += size;
      }
    }
    g = end;
  }
  return out;
}

namespace {

LocalInformation& unitFor(std::map<std::vector<RadarIndex>, LocalInformation>& units,
                          std::vector<RadarIndex> radars) {
  auto it = units.find(radars);
  if (it == units.end()) {
    LocalInformation li;
    const auto n = static_cast<Eigen::Index>(kBiasDim * radars.size());
    li.Y = MatX::Zero(n, n);
    li.y = VecX::Zero(n);
    li.radars = radars;
    it = units.emplace(std::move(radars), std::move(li)).first;
  }
  return it->second;
}

std::vector<LocalInformation> values(std::map<std::vector<RadarIndex>, LocalInformation>& units) {
  std::vector<LocalInformation> out;
  out.reserve(units.size());
  for (auto& [key, li] : units) out.push_back(std::move(li));
  return out;
}

}  // namespace

std::vector<LocalInformation> ExactFusion::evaluate(const std::vector<RadarSite>& sites,
                                                    const BiasModel& model,
                                                    const std::vector<TargetScan>& target_scans,
                                                    const VecX& b_lin, JacobianPoint point) const {
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  for (const TargetScan& ts : target_scans) {
    std::vector<RadarIndex> radars;
    for (const Report* r : ts.reports) radars.push_back(r->radar);
    addTargetScanInformation(sites, model, ts.reports, ts.reference, b_lin, point,
                             unitFor(units, std::move(radars)));
  }
  return values(units);
}

std::vector<LocalInformation> NaivePairsFusion::evaluate(
    const std::vector<RadarSite>& sites, const BiasModel& model,
    const std::vector<TargetScan>& target_scans, const VecX& b_lin, JacobianPoint point) const {
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  for (const TargetScan& ts : target_scans) {
    for (std::size_t i = 0; i < ts.reports.size(); ++i) {
      for (std::size_t j = i + 1; j < ts.reports.size(); ++j) {
        const Report& a = *ts.reports[i];
        const Report& b = *ts.reports[j];
        const Vec6 bl = pairBiases(b_lin, a.radar, b.radar);
        const PairLinearization lin =
            linearizePair(sites[a.radar], sites[b.radar], model, a.polar, b.polar, bl, point);
        LocalInformation& u = unitFor(units, {a.radar, b.radar});
        addPseudoMeasurement(lin, bl, u.Y, u.y);
        ++u.measurements;
      }
    }
  }
  return values(units);
}

void NetworkOptions::validate(std::size_t num_radars) const {
  if (max_iterations < 1)
    throw InputError("max_iterations", "must be >= 1, got " + std::to_string(max_iterations));
  if (!(iteration_step > 0.0))
    throw InputError("iteration_step", "must be > 0, got " + std::to_string(iteration_step));
  if (!(relinearize_growth >= 0.0))
    throw InputError("relinearize_growth",
                     "must be >= 0, got " + std::to_string(relinearize_growth));
  observability.validate();
  if (!priors.empty() && priors.size() != num_radars)
    throw InputError("priors", "must have one entry per radar (" + std::to_string(num_radars) +
                                   "), got " + std::to_string(priors.size()));
  for (std::size_t i = 0; i < priors.size(); ++i) {
    const std::string field = "radars[" + std::to_string(i) + "]";
    if (priors[i].reference && priors[i].sigma)
      throw InputError(field,
                       "a reference radar is known to be bias-free; it cannot also have "
                       "prior_sigma (give one or the other)");
    if (priors[i].sigma) {
      for (int k = 0; k < kBiasDim; ++k) {
        const double v = (*priors[i].sigma)[k];
        if (!(std::isfinite(v) && v > 0.0)) {
          std::ostringstream os;
          os << "must be positive and finite, got " << v;
          throw InputError(field + ".prior_sigma." + std::string(biasComponentName(k)), os.str());
        }
      }
    }
  }
}

NetworkEstimator::NetworkEstimator(std::vector<RadarSite> sites,
                                   std::shared_ptr<const BiasModel> model,
                                   std::shared_ptr<const ScanFusion> fusion, NetworkOptions options)
    : sites_(std::move(sites)),
      model_(std::move(model)),
      fusion_(std::move(fusion)),
      options_(std::move(options)) {
  validateSites(sites_);
  options_.validate(sites_.size());
  if (!model_) throw InputError("model", "a bias model is required");
  if (!fusion_) throw InputError("fusion", "a fusion strategy is required");
  const int m = static_cast<int>(sites_.size());
  info_ = BiasInformation(m);
  b_lin_ = VecX::Zero(info_.dim());
  fixed_ = referenceMask(options_.priors, info_.dim());
}

VecX priorInformation(const std::vector<RadarPrior>& priors, int dim) {
  VecX out = VecX::Zero(dim);
  for (std::size_t r = 0; r < priors.size(); ++r)
    if (priors[r].sigma)
      out.segment<kBiasDim>(biasOffset(static_cast<RadarIndex>(r))) =
          priors[r].sigma->cwiseAbs2().cwiseInverse();
  return out;
}

std::vector<bool> referenceMask(const std::vector<RadarPrior>& priors, int dim) {
  std::vector<bool> out(static_cast<std::size_t>(dim), false);
  for (std::size_t r = 0; r < priors.size(); ++r)
    if (priors[r].reference)
      for (int k = 0; k < kBiasDim; ++k) out[biasOffset(static_cast<RadarIndex>(r)) + k] = true;
  return out;
}

BiasInformation NetworkEstimator::withPriors(const BiasInformation& info) const {
  BiasInformation out = info;
  out.Y.diagonal() += priorInformation(options_.priors, info.dim());  // prior mean 0
  return out;
}

BiasEstimate NetworkEstimator::estimate() const {
  return solveBias(withPriors(info_), sites_, fixed_, options_.observability);
}

bool NetworkEstimator::linearizationSolve(const BiasInformation& info, VecX& b) const {
  const int n = info.dim();
  std::vector<int> slot(n, -1);
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (!fixed_[i]) slot[i] = m++;
  const VecX s = noiseScale(sites_);
  const BiasInformation& with = info;
  // Diagonal prior information, added below without a copy of Y.
  const VecX prior = priorInformation(options_.priors, n);
  double dmax = 0.0;
  for (int i = 0; i < n; ++i)
    if (slot[i] >= 0) dmax = std::max(dmax, (with.Y(i, i) + prior[i]) * s[i] * s[i]);
  if (!(dmax > 0.0)) return false;
  std::vector<Eigen::Triplet<double>> trip;
  const int radars = static_cast<int>(sites_.size());
  for (int ra = 0; ra < radars; ++ra) {
    for (int rb = 0; rb < radars; ++rb) {
      const auto blk = with.Y.block<kBiasDim, kBiasDim>(biasOffset(ra), biasOffset(rb));
      if (ra != rb && blk.cwiseAbs().maxCoeff() == 0.0) continue;
      for (int i = 0; i < kBiasDim; ++i)
        for (int j = 0; j < kBiasDim; ++j) {
          const int gi = biasOffset(ra) + i, gj = biasOffset(rb) + j;
          if (slot[gi] < 0 || slot[gj] < 0) continue;
          double v = blk(i, j) * s[gi] * s[gj];
          if (gi == gj) v += prior[gi] * s[gi] * s[gi] + 1e-9 * dmax;
          trip.emplace_back(slot[gi], slot[gj], v);
        }
    }
  }
  Eigen::SparseMatrix<double> A(m, m);
  A.setFromTriplets(trip.begin(), trip.end());
  VecX rhs(m);
  for (int i = 0; i < n; ++i)
    if (slot[i] >= 0) rhs[slot[i]] = s[i] * with.y[i];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  if (ldlt.info() != Eigen::Success) return false;
  const VecX x = ldlt.solve(rhs);
  b = VecX::Zero(n);
  for (int i = 0; i < n; ++i)
    if (slot[i] >= 0) b[i] = s[i] * x[slot[i]];
  return b.allFinite();
}

void NetworkEstimator::addScan(const Scan& scan) {
  const std::vector<TargetScan> ts = fusion_->group(scan, sites_.size(), intake_, order_);
  if (ts.empty()) return;
  const VecX scale = noiseScale(sites_);
  std::vector<LocalInformation> units;
  for (int iter = 1;; ++iter) {
    units = fusion_->evaluate(sites_, *model_, ts, b_lin_, options_.jacobian);
    fusion_->merge(units, 1.0, info_);  // in unit order: deterministic
    if (!options_.relinearize) break;
    double trace = 0.0;
    for (int i = 0; i < info_.dim(); ++i) trace += info_.Y(i, i) * scale[i] * scale[i];
    if (iter == 1 && trace_at_solve_ > 0.0 &&
        trace <= (1.0 + options_.relinearize_growth) * trace_at_solve_)
      break;
    trace_at_solve_ = trace;
    // Iterated update: re-linearise this scan at the estimate that includes it (Pitfall 2).
    VecX b_new;
    if (!linearizationSolve(info_, b_new)) break;
    const double step = (b_new - b_lin_).cwiseQuotient(scale).cwiseAbs().maxCoeff();
    b_lin_ = b_new;
    if (step <= options_.iteration_step || iter >= options_.max_iterations) break;
    fusion_->merge(units, -1.0, info_);  // undo; evaluate again at the new point
  }
  // Per-unit totals: both sequences are sorted by radar set.
  for (LocalInformation& u : units) {
    auto it = units_.lower_bound(u.radars);
    if (it == units_.end() || it->first != u.radars) {
      units_.emplace_hint(it, u.radars, std::move(u));
      continue;
    }
    it->second.Y += u.Y;
    it->second.y += u.y;
    it->second.measurements += u.measurements;
  }
}

std::vector<TargetScan> ScanFusion::group(const Scan& scan, std::size_t num_radars,
                                          IntakeCounts& intake, GroupingBuffer& order) const {
  return groupTargetScans(scan, num_radars, intake, order);
}

void ScanFusion::merge(const std::vector<LocalInformation>& units, double sign,
                       BiasInformation& info) const {
  for (const LocalInformation& u : units) mergeLocal(u, info, sign);
}

}  // namespace radreg
