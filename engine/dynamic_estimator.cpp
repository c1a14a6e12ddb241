#include "radreg/engine/dynamic_estimator.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

#include "detail/clock_gauge.hpp"
#include "detail/dynamic_target.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/target_scan.hpp"

namespace radreg {

// ---------------------------------------------------------------------------------------------
// DynamicEstimator

namespace {

// Whether the chi-square `c` with `dof` > 0 degrees of freedom has an upper-tail probability
// below `alpha`. A value at or below its mean has a tail of at least 0.317 (dof 1; more for
// more), so for the usual alphas it is not, without the incomplete gamma function: most
// targets' costs are near their dof.
bool tailBelow(double c, double dof, double alpha) {
  if (c <= dof && alpha <= 0.3) return false;
  const boost::math::chi_squared d(dof);
  return boost::math::cdf(boost::math::complement(d, c)) < alpha;
}

}  // namespace

DynamicEstimator::DynamicEstimator(std::vector<RadarSite> sites,
                                   std::shared_ptr<const BiasModel> model, DynamicOptions options,
                                   const Parallel& parallel)
    : sites_(std::move(sites)),
      model_(std::move(model)),
      options_(std::move(options)),
      parallel_(parallel),
      guard_(options_.divergence) {
  validateSites(sites_);
  refuseAtmosphereBlock(sites_, "dynamic estimator");
  options_.validate(sites_.size());
  const int dim = kBiasDim * static_cast<int>(sites_.size());
  noise_ = noiseScale(sites_);
  prior_ = priorTerm(options_.priors, options_.prior, dim);
  fixed_ = referenceMask(options_.priors, dim);
  for (int i = kTimeOffset; i < dim; i += kBiasDim) time_offsets_ = time_offsets_ || !fixed_[i];
  total_ = BiasInformation(static_cast<int>(sites_.size()));
  retired_ = total_;
  b_lin_ = VecX::Zero(dim);
  solve();
}

bool DynamicEstimator::jumped(const Target& t, const TargetObservations& obs, double time_s) const {
  if (!t.has_state || t.times.size() < 2) return false;
  Mat3 P_fused;
  const Vec3 fused = fusedPosition(sites_, *model_, obs, b_lin_, &P_fused);
  const Vec3 last = t.fusedPosition(t.times.size() - 1, b_lin_, sites_, *model_);
  const double dt = std::max(0.0, time_s - t.times.back());
  // However it turns, a target covers at most its speed (plus what the hardest acceleration
  // adds, plus six sigmas of the speed) times the time, between two fused positions known to
  // six sigmas each. A straight-line fit of a turning target keeps its speed, not its line.
  const Mat3 P_vv = t.inverse.inverse.block<3, 3>(kVel, kVel);
  const auto sd = [](double trace) {
    return std::isfinite(trace) && trace > 0.0 ? std::sqrt(trace) : 0.0;
  };
  const double speed = t.state.segment<3>(kVel).norm() + 6.0 * sd(P_vv.trace());
  const double reach = (speed + kMaxTargetAccelerationMps2 * dt) * dt + 12.0 * sd(P_fused.trace());
  const double d = (fused - last).norm();
  return std::isfinite(d) && std::isfinite(speed) && d > reach;
}

void DynamicEstimator::retire(double now_s, const std::vector<char>* also) {
  // Which go: the targets silent for retire_after_s, then, past max_open_targets, those of the
  // rest silent the longest (ties by label: the same choice on any schedule).
  std::vector<char> go(targets_.size(), 0);
  std::vector<std::size_t> open;
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    if (now_s - targets_[k]->times.back() > options_.retire_after_s || (also && (*also)[k]))
      go[k] = 1;
    else
      open.push_back(k);
  }
  const auto limit = static_cast<std::size_t>(options_.max_open_targets);
  if (open.size() > limit) {
    const std::size_t excess = open.size() - limit;
    std::nth_element(open.begin(), open.begin() + static_cast<std::ptrdiff_t>(excess - 1),
                     open.end(), [&](std::size_t a, std::size_t b) {
                       const Target &ta = *targets_[a], &tb = *targets_[b];
                       return ta.times.back() != tb.times.back() ? ta.times.back() < tb.times.back()
                                                                 : ta.label < tb.label;
                     });
    for (std::size_t i = 0; i < excess; ++i) go[open[i]] = 1;
    retired_for_limit_ += static_cast<std::int64_t>(excess);
  }
  // Targets in index order; each retired one's information joins retired_ in that order, so
  // the sums do not depend on the schedule.
  std::size_t kept = 0;
  bool any = false;
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    Target& t = *targets_[k];
    if (go[k]) {
      mergeLocal(t.local, retired_);
      int rank = 0;
      const double c = t.info.conditionalCost(t.inverse, t.localBias(b_lin_), &rank);
      const double dof = static_cast<double>(t.info.observations() - rank);
      if (dof > 0.0) {
        retired_chi2_ += c;
        retired_dof_ += dof;
        ++retired_tested_;
        if (tailBelow(c, dof, options_.consistency_alpha)) ++retired_flagged_;
      }
      index_.erase(t.label);
      ++retired_targets_;
      any = true;
      continue;
    }
    if (kept != k) {
      targets_[kept] = std::move(targets_[k]);
      index_[targets_[kept]->label] = kept;
    }
    ++kept;
  }
  targets_.resize(kept);
  if (any) targets_.shrink_to_fit();
}

DynamicEstimator::~DynamicEstimator() = default;

std::size_t DynamicEstimator::numTargets() const { return targets_.size(); }

BiasInformation DynamicEstimator::information() const { return total_; }

void DynamicEstimator::solve() {
  // The sum over targets in target order (eq. 20): the same bits for any schedule.
  total_ = retired_;
  for (const auto& t : targets_) mergeLocal(t->local, total_);
  // Cooperative targets' own reports carry the network's time: no gauge then.
  std::vector<bool> anchors;
  const std::vector<bool> relative =
      time_offsets_ && intake_.references_used == 0
          ? detail::removeClockGauge(total_, fixed_, noise_, anchors)
          : std::vector<bool>(static_cast<std::size_t>(total_.dim()), false);
  BiasInformation with_prior = total_;
  with_prior.Y += prior_.Y;
  with_prior.y += prior_.y;
  estimate_ = solveBias(with_prior, sites_, fixed_, options_.observability);
  // Linearised only at components that passed the observability test: a minimum-norm value of
  // one that did not is no estimate (docs/model.md sec. 5).
  for (int i = 0; i < b_lin_.size(); ++i)
    if (estimate_.observable[i] && std::isfinite(estimate_.mean[i])) b_lin_[i] = estimate_.mean[i];
  // The relative clocks (eq. 4d) are linearised in the gauge where each group's first clock
  // stays at zero, where the difference to it is observable: every point along the gauge is
  // the same network, and this one keeps the clocks' differences, which the data fix (left at
  // zero, the targets' states and the residual test of sec. 21 would carry a misfit of those
  // differences times the targets' speeds). The other components are the same in either gauge.
  if (std::find(relative.begin(), relative.end(), true) != relative.end()) {
    std::vector<bool> anchored = fixed_;
    for (std::size_t i = 0; i < anchored.size(); ++i) anchored[i] = anchored[i] || anchors[i];
    const BiasEstimate rel = solveBias(with_prior, sites_, anchored, options_.observability);
    for (std::size_t i = 0; i < relative.size(); ++i)
      if (relative[i] && !anchors[i] && !estimate_.observable[i]) {  // (a prior fixes it)
        const auto k = static_cast<Eigen::Index>(i);
        b_lin_[k] = rel.observable[i] && std::isfinite(rel.mean[k]) ? rel.mean[k] : b_lin_[k];
      }
  }
}

void DynamicEstimator::splitJumps(const std::vector<TargetObservations>& groups, double time_s) {
  // A label that jumped is another aircraft: its old target is retired before the scan.
  // One task per group (each reads its own target), flags written by index.
  std::vector<char> jump(groups.size(), 0);
  parallel_.forRange(groups.size(), 16, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t g = b0; g < b1; ++g) {
      const auto it = index_.find(groups[g].target);
      jump[g] = it != index_.end() && jumped(*targets_[it->second], groups[g], time_s);
    }
  });
  std::vector<char> split(targets_.size(), 0);
  std::int64_t splits = 0;
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (jump[g]) {
      split[index_.at(groups[g].target)] = 1;
      ++splits;
    }
  if (splits > 0) {
    retire(time_s, &split);
    label_splits_ += splits;
  }
}

std::vector<std::size_t> DynamicEstimator::appendObservations(
    const std::vector<TargetObservations>& groups, double time_s) {
  std::vector<std::size_t> touched;
  touched.reserve(groups.size());
  for (const TargetObservations& o : groups) {
    auto [it, fresh] = index_.try_emplace(o.target, targets_.size());
    if (fresh) {
      auto t = std::make_unique<Target>();
      t->label = o.target;
      t->profile = options_.process_noise.of(o.target);
      t->centre = options_.earth_centre_m;
      t->gate = time_offsets_;
      t->info = TargetInformation(time_s);
      t->starts.push_back(0);
      targets_.push_back(std::move(t));
    }
    Target& t = *targets_[it->second];
    for (const Report* r : o.reports)
      t.entries.push_back({r->radar, r->polar, r->extra_sigma_m * r->extra_sigma_m});
    if (o.reference)
      t.entries.push_back({detail::kOwnPosition, o.reference->position,
                           o.reference->sigma_m * o.reference->sigma_m});
    if (!t.times.empty() && t.times.back() == time_s) {
      t.starts.back() = static_cast<std::uint32_t>(t.entries.size());  // same time: one scan
    } else {
      t.times.push_back(time_s);
      t.starts.push_back(static_cast<std::uint32_t>(t.entries.size()));
    }
    touched.push_back(it->second);
  }
  return touched;
}

void DynamicEstimator::filterStep(const std::vector<std::size_t>& touched) {
  // Each target's filter step is independent of the others: one task per target, each writing
  // only its own filter (eqs. 17-20).
  const VecX b = b_lin_;
  parallel_.forRange(touched.size(), 4, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t k = b0; k < b1; ++k) {
      Target& t = *targets_[touched[k]];
      if (t.times.size() == 1 && t.lin_b.size() == 0) {
        t.addScanObservations(0, b, sites_, *model_, nullptr);
        t.snapshot(b);
      } else {
        // A second report group at the same time was merged into the last scan: replay it.
        if (t.info.time() == t.times.back() && t.info.observations() > 0) {
          t.replay(b, sites_, *model_);
          continue;
        }
        t.addScanObservations(t.times.size() - 1, b, sites_, *model_, nullptr);
      }
      t.refresh(b);
    }
  });
}

void DynamicEstimator::relinearize() {
  // Re-linearisation: replay the targets whose biases have moved since they were linearised.
  for (int it = 0; it < options_.max_iterations; ++it) {
    std::vector<std::size_t> moved;
    for (std::size_t k = 0; k < targets_.size(); ++k) {
      const Target& t = *targets_[k];
      double step = 0.0;
      for (std::size_t r = 0; r < t.lin_radars.size(); ++r)
        for (int c = 0; c < kBiasDim; ++c) {
          const int gi = biasOffset(t.lin_radars[r]) + c;
          step = std::max(step, std::abs(b_lin_[gi] - t.lin_b[kBiasDim * static_cast<int>(r) + c]) /
                                    noise_[gi]);
        }
      if (step > options_.relinearize_step) moved.push_back(k);
    }
    if (moved.empty()) break;
    const VecX bb = b_lin_;
    parallel_.forRange(moved.size(), 4, [&](std::size_t b0, std::size_t b1) {
      for (std::size_t k = b0; k < b1; ++k) targets_[moved[k]]->replay(bb, sites_, *model_);
    });
    replays_ += static_cast<std::int64_t>(moved.size());
    solve();
  }
}

void DynamicEstimator::addScan(const Scan& scan) {
  checkScanTime(scan.time_s, last_time_);
  if (std::isfinite(options_.retire_after_s) ||
      targets_.size() > static_cast<std::size_t>(options_.max_open_targets))
    retire(scan.time_s);
  // Intake: every report is used or counted as rejected with its reason. Each target's
  // observations become one new scan of that target.
  const std::vector<TargetObservations> groups = groupByTarget(scan, sites_, intake_);
  if (options_.split_jumps) splitJumps(groups, scan.time_s);
  filterStep(appendObservations(groups, scan.time_s));
  solve();
  if (options_.relinearize) relinearize();
  checkDivergence();
}

void DynamicEstimator::checkDivergence() {
  // Once per scan, after the last re-linearisation: the step from the last scan's estimate
  // and the data's cost at this one (eqs. 22, 33).
  const MotionConsistency c = consistency();
  guard_.check(estimate_, c.chi2, c.dof, &sites_);
}

MotionConsistency DynamicEstimator::consistency() const {
  MotionConsistency out;
  out.alpha = options_.consistency_alpha;
  out.chi2 = retired_chi2_;
  out.dof = retired_dof_;
  out.targets = retired_tested_;
  out.targets_flagged = retired_flagged_;
  const VecX& b = b_lin_;
  for (const auto& tp : targets_) {
    const Target& t = *tp;
    int rank = 0;
    const double c = t.info.conditionalCost(t.inverse, t.localBias(b), &rank);
    const double dof = static_cast<double>(t.info.observations() - rank);
    if (dof <= 0.0) continue;
    ++out.targets;
    out.chi2 += c;
    out.dof += dof;
    if (tailBelow(c, dof, out.alpha)) ++out.targets_flagged;
  }
  // The biases are fitted to the same data: their observable components use up degrees of
  // freedom too.
  out.dof -= estimate_.rank;
  if (out.dof > 0.0) {
    const boost::math::chi_squared d(out.dof);
    out.p_value = boost::math::cdf(boost::math::complement(d, out.chi2));
  }
  out.flagged = out.p_value < out.alpha;
  return out;
}

}  // namespace radreg
