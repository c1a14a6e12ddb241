// The dynamic estimator's state as plain data (DynamicEstimator::State): what it has learnt,
// copied out, and checked and copied back in on restore.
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

DynamicEstimator::State DynamicEstimator::state() const {
  State s;
  for (const auto& tp : targets_) {
    const Target& t = *tp;
    TargetState ts;
    ts.label = t.label;
    for (const detail::Entry& e : t.entries) ts.observations.push_back({e.radar, e.value, e.var});
    ts.times = t.times;
    ts.starts = t.starts;
    ts.filter = t.info.parts();
    ts.local = t.local;
    ts.lin_radars = t.lin_radars;
    ts.lin_b = t.lin_b;
    ts.state = t.state;
    ts.has_state = t.has_state;
    ts.smooth = t.smooth;
    s.targets.push_back(std::move(ts));
  }
  s.retired = retired_;
  s.retired_targets = retired_targets_;
  s.retired_for_limit = retired_for_limit_;
  s.label_splits = label_splits_;
  s.retired_chi2 = retired_chi2_;
  s.retired_dof = retired_dof_;
  s.retired_tested = retired_tested_;
  s.retired_flagged = retired_flagged_;
  s.linearization_point = b_lin_;
  s.intake = intake_;
  s.replays = replays_;
  s.last_time_s = last_time_;
  s.divergence = guard_.state();
  return s;
}

namespace {

// The state's scalars: last time, retirement counts and the retired targets' chi-square.
void checkCounts(const DynamicEstimator::State& s) {
  if (!(std::isfinite(s.last_time_s) ||
        (s.last_time_s < 0 && std::isinf(s.last_time_s) && s.targets.empty())))
    throw InputError("last_time_s", "must be finite (or -inf before the first scan)");
  if (s.retired_for_limit < 0 || s.retired_for_limit > s.retired_targets)
    throw InputError("retired_for_limit", "must be in [0, retired_targets]");
  if (s.label_splits < 0 || s.label_splits > s.retired_targets)
    throw InputError("label_splits", "must be in [0, retired_targets]");
  for (const std::int64_t n : {s.retired_targets, s.replays, std::int64_t{s.retired_tested},
                               std::int64_t{s.retired_flagged}})
    if (n < 0) throw InputError("retired_targets", "counts must be >= 0");
  if (!(std::isfinite(s.retired_chi2) && s.retired_chi2 >= 0.0 && std::isfinite(s.retired_dof) &&
        s.retired_dof >= 0.0))
    throw InputError("retired_chi2", "must be finite and >= 0");
}

}  // namespace

std::unique_ptr<DynamicEstimator::Target> DynamicEstimator::restoreTarget(
    const TargetState& ts, const std::string& f, double last_time_s) const {
  const int m = static_cast<int>(sites_.size());
  auto t = std::make_unique<Target>();
  t->label = ts.label;
  t->profile = options_.process_noise.of(ts.label);
  t->centre = options_.earth_centre_m;
  t->gate = time_offsets_;
  for (const auto& o : ts.observations) {
    if (o.radar < detail::kOwnPosition || o.radar >= m)
      throw InputError(f + ".observations.radar",
                       "radar index " + std::to_string(o.radar) + " is outside the network");
    if (!(o.value.allFinite() && std::isfinite(o.var) && o.var >= 0.0))
      throw InputError(f + ".observations", "values must be finite, variances >= 0");
    t->entries.push_back({o.radar, o.value, o.var});
  }
  if (ts.times.empty()) throw InputError(f + ".times", "a target has at least one scan");
  for (std::size_t g = 0; g < ts.times.size(); ++g)
    if (!std::isfinite(ts.times[g]) || (g > 0 && ts.times[g] <= ts.times[g - 1]) ||
        ts.times[g] > last_time_s)
      throw InputError(f + ".times", "must be finite, increasing and not after last_time_s");
  if (ts.starts.size() != ts.times.size() + 1 || ts.starts.front() != 0 ||
      ts.starts.back() != ts.observations.size() ||
      !std::is_sorted(ts.starts.begin(), ts.starts.end()))
    throw InputError(f + ".starts",
                     "must rise from 0 to the number of observations, one per scan and the end");
  t->times = ts.times;
  t->starts = ts.starts;
  t->info = TargetInformation::fromParts(ts.filter, m, f + ".filter");
  checkLocalInformation(f + ".local", ts.local, m, noise_);
  if (ts.local.radars != t->info.radars())
    throw InputError(f + ".local.radars", "must be the filter's radars");
  for (const auto& o : ts.observations)
    if (o.radar != detail::kOwnPosition &&
        !std::binary_search(t->info.radars().begin(), t->info.radars().end(), o.radar))
      throw InputError(f + ".observations.radar",
                       "radar " + std::to_string(o.radar) + " has no block in the filter");
  checkRadarList(f + ".lin_radars", ts.lin_radars, m);
  checkVector(f + ".lin_b", ts.lin_b, kBiasDim * static_cast<int>(ts.lin_radars.size()));
  if (ts.has_state && !ts.state.allFinite())
    throw InputError(f + ".state", "must be finite when has_state");
  if (ts.smooth.size() > ts.times.size())  // of the scans at the last replay
    throw InputError(f + ".smooth", "must have at most one position per scan");
  for (const Vec6& p : ts.smooth)  // NaN: not determined yet (all six)
    if (!p.allFinite() && !p.array().isNaN().all())
      throw InputError(f + ".smooth", "a state is finite, or not determined (all NaN)");
  t->local = ts.local;
  t->inverse = t->info.stateInverse();
  t->lin_radars = ts.lin_radars;
  t->lin_b = ts.lin_b;
  t->state = ts.state;
  t->has_state = ts.has_state;
  t->smooth = ts.smooth;
  t->noteMotion(t->state, t->has_state);
  return t;
}

void DynamicEstimator::restore(const State& s) {
  const int m = static_cast<int>(sites_.size());
  checkBiasInformation("retired", s.retired, m, noise_);
  checkVector("linearization_point", s.linearization_point, kBiasDim * m);
  s.intake.validate("intake");
  checkCounts(s);
  std::vector<std::unique_ptr<Target>> targets;
  std::unordered_map<std::uint64_t, std::size_t> index;
  for (std::size_t k = 0; k < s.targets.size(); ++k) {
    const TargetState& ts = s.targets[k];
    const std::string f = "targets[" + std::to_string(k) + "]";
    if (!index.emplace(ts.label, k).second)
      throw InputError(f + ".label", "label " + std::to_string(ts.label) + " given twice");
    targets.push_back(restoreTarget(ts, f, s.last_time_s));
  }
  targets_ = std::move(targets);
  index_ = std::move(index);
  retired_ = s.retired;
  retired_targets_ = s.retired_targets;
  retired_for_limit_ = s.retired_for_limit;
  label_splits_ = s.label_splits;
  retired_chi2_ = s.retired_chi2;
  retired_dof_ = s.retired_dof;
  retired_tested_ = s.retired_tested;
  retired_flagged_ = s.retired_flagged;
  b_lin_ = s.linearization_point;
  intake_ = s.intake;
  replays_ = s.replays;
  last_time_ = s.last_time_s;
  guard_.restore(s.divergence, kBiasDim * m);
  solve();
  if (!guard_.state().reason.empty()) markDiverged(estimate_);
}

}  // namespace radreg
