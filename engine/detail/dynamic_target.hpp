// One target of the dynamic estimator: its stored observations, its information filter and
// its linearisation (docs/model.md sec. 12). Private to the engine: the estimator and its
// saved state (DynamicEstimator::state, restore) share it.
#pragma once

#include <optional>
#include <vector>

#include "position_fusion.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/motion.hpp"

namespace radreg {

namespace detail {
// One stored observation: a radar report, or (radar kOwnPosition) a cooperative target's own
// position report, kept so that the target can be linearised again.
constexpr RadarIndex kOwnPosition = -1;
struct Entry {
  RadarIndex radar = 0;
  Vec3 value = Vec3::Zero();  // polar report, or ENU position
  double var = 0.0;           // extra isotropic ENU variance, or the position's variance
};

}  // namespace detail

struct DynamicEstimator::Target {
  std::uint64_t label = 0;
  ProcessNoiseProfile profile;
  std::vector<detail::Entry> entries;
  std::vector<double> times;          // per scan of this target
  std::vector<std::uint32_t> starts;  // first entry of each scan; one past the end at back
  TargetInformation info;
  LocalInformation local;                   // info.marginal(), refreshed after every change
  TargetInformation::StateInverse inverse;  // info.stateInverse(), refreshed with `local`
  std::vector<RadarIndex> lin_radars;       // biases at the last (re)linearisation
  VecX lin_b;
  Vec6 state = Vec6::Zero();  // the state at info.time() given the biases then
  bool has_state = false;
  std::vector<Vec6> smooth;    // with process noise: last smoothed states
  std::optional<Vec3> centre;  // of a curved earth: the targets fly level (eq. 16b)
  std::vector<Vec6> shifts;    // the known state change into each scan, at its last prediction
  // Some radar estimates its time offset: the velocity enters the linearisation only once it
  // is significant (moving), else a target at rest would show the offsets its velocity noise
  // makes up (eq. 4c).
  bool gate = false;
  bool moving = true;

  // Whether the velocity of the state x at info.time() differs from zero beyond its noise:
  // v' P_vv^-1 v above the chi-square 3-dof quantile at 1e-3.
  void noteMotion(const Vec6& x, bool determined) {
    if (!gate) return;
    moving = false;
    if (!determined) return;
    const Mat3 P = inverse.inverse.block<3, 3>(kVel, kVel);
    const Eigen::LDLT<Mat3> ldlt(P);
    const Vec3 v = x.segment<3>(kVel);
    moving = ldlt.info() == Eigen::Success && v.dot(ldlt.solve(v)) > kMovingChi2;
  }
  static constexpr double kMovingChi2 = 16.27;

  // The known state change from the state at info.time() to `t` (level flight), or zero.
  Vec6 shiftTo(double t) const {
    if (!centre || !has_state) return Vec6::Zero();
    return accelerationShift(levelFlightAcceleration(state, *centre), t - info.time());
  }

  void refresh(const VecX& b) {
    inverse = info.stateInverse();
    local = info.marginal(inverse, localBias(b), state, has_state);
    noteMotion(state, has_state);
  }

  VecX localBias(const VecX& b) const {
    VecX out(kBiasDim * info.radars().size());
    for (std::size_t i = 0; i < info.radars().size(); ++i)
      out.segment<kBiasDim>(kBiasDim * static_cast<int>(i)) =
          b.segment<kBiasDim>(biasOffset(info.radars()[i]));
    return out;
  }

  void snapshot(const VecX& b) {
    lin_radars = info.radars();
    lin_b = localBias(b);
  }

  // Information-weighted fusion of scan g's bias-corrected reports: the linearisation point of
  // a target whose state the data do not fix yet.
  Vec3 fusedPosition(std::size_t g, const VecX& b, const std::vector<RadarSite>& sites,
                     const BiasModel& model) const {
    detail::PositionFusion f;
    for (std::uint32_t e = starts[g]; e < starts[g + 1]; ++e) {
      const detail::Entry& en = entries[e];
      if (en.radar == detail::kOwnPosition)
        f.addPosition(en.value, en.var);
      else
        f.addRadar(sites[static_cast<std::size_t>(en.radar)], model, en.value,
                   b.segment<kBiasDim>(biasOffset(en.radar)), en.var);
    }
    return f.solve();
  }

  // Predicts to scan g and adds its observations, each linearised at x0 (eq. 19): `given`
  // if set, else the last scan's state predicted, else the fused reports at rest (the velocity
  // is not known yet: the time offsets go unseen until the target is linearised again).
  void addScanObservations(std::size_t g, const VecX& b, const std::vector<RadarSite>& sites,
                           const BiasModel& model, const Vec6* given) {
    const Vec6 shift = g > 0 ? shiftTo(times[g]) : Vec6::Zero();
    if (shifts.size() < times.size()) shifts.resize(times.size(), Vec6::Zero());
    shifts[g] = shift;
    info.predictTo(times[g], profile.over(info.time(), times[g]), shift);
    for (std::uint32_t e = starts[g]; e < starts[g + 1]; ++e)
      if (entries[e].radar != detail::kOwnPosition) info.slot(entries[e].radar);
    Vec6 x0 = Vec6::Zero();
    if (given) {
      x0 = *given;
    } else if (has_state && g > 0) {
      // The last scan's state, predicted (the mean moves with F whatever the process noise).
      x0.segment<3>(kPos) = state.segment<3>(kPos) +
                            state.segment<3>(kVel) * (times[g] - times[g - 1]) +
                            shift.segment<3>(kPos);
      x0.segment<3>(kVel) = state.segment<3>(kVel) + shift.segment<3>(kVel);
    } else {
      x0.segment<3>(kPos) = fusedPosition(g, b, sites, model);
    }
    if (!moving) x0.segment<3>(kVel).setZero();
    for (std::uint32_t e = starts[g]; e < starts[g + 1]; ++e) {
      const detail::Entry& en = entries[e];
      if (en.radar == detail::kOwnPosition) {
        info.addPositionObservation(en.value, std::sqrt(en.var));
        continue;
      }
      const LinearizedReport l =
          linearizeReport(sites[static_cast<std::size_t>(en.radar)], model, en.value, en.var, x0,
                          b.segment<kBiasDim>(biasOffset(en.radar)));
      info.addRadarObservation(info.slot(en.radar), l.J_y_p, l.J_y_b, l.W, l.y, l.tau);
    }
  }

  // One forward pass over the stored scans at `b`, linearised at the states `points` where
  // given (NaN: not given). With `smoothed`, also the fixed-interval smoothed states given `b`
  // (Rauch-Tung-Striebel on the state conditional on the biases, eq. 21), NaN where the
  // state is not yet determined.
  void forward(const VecX& b, const std::vector<RadarSite>& sites, const BiasModel& model,
               const std::vector<Vec6>* points, std::vector<Vec6>* smoothed) {
    info = TargetInformation(times.front());
    has_state = false;
    const std::size_t n = times.size();
    std::vector<Vec6> xf(smoothed ? n : 0);
    std::vector<Mat6> Pf(smoothed ? n : 0);
    std::vector<char> ok(smoothed ? n : 0, 0);
    for (std::size_t g = 0; g < n; ++g) {
      const Vec6* given = points && (*points)[g].allFinite() ? &(*points)[g] : nullptr;
      addScanObservations(g, b, sites, model, given);
      // The state is needed to smooth, or to predict the next scan's point when not given;
      // the marginal at the end is the caller's.
      const bool next_given = g + 1 < n && points && (*points)[g + 1].allFinite();
      // Level flight needs the state at every scan for the next one's known acceleration.
      if (!smoothed && (g + 1 == n || (next_given && !centre))) continue;
      has_state = info.conditionalState(localBias(b), state);
      if (smoothed && has_state) {
        xf[g] = state;
        Pf[g] = info.stateCovariance();
        ok[g] = 1;
      }
    }
    if (!smoothed) return;
    smoothed->assign(n, Vec6::Constant(std::numeric_limits<double>::quiet_NaN()));
    if (!ok[n - 1]) return;
    Vec6 xs = xf[n - 1];
    smoothed->back() = xs;
    for (std::size_t g = n - 1; g-- > 0;) {
      if (!ok[g]) break;
      const double dt = times[g + 1] - times[g];
      Mat6 F = Mat6::Identity();
      F.block<3, 3>(kPos, kVel) = dt * Mat3::Identity();
      const auto G = processNoiseInput(dt);
      const double q = profile.over(times[g], times[g + 1]);
      const Mat6 Pp = F * Pf[g] * F.transpose() + q * q * G * G.transpose();
      const Mat6 C = Pf[g] * F.transpose() * Pp.ldlt().solve(Mat6::Identity());
      xs = xf[g] + C * (xs - (F * xf[g] + shifts[g + 1]));
      (*smoothed)[g] = xs;
    }
  }

  // Rebuilds the filter from the stored reports at `b`, linearised at the target's smoothed
  // states given `b`: on a straight line, the line the filter ends with; with process noise,
  // a forward pass and its RTS smoother, then the pass that is kept.
  void replay(const VecX& b, const std::vector<RadarSite>& sites, const BiasModel& model) {
    std::vector<Vec6> points;
    Vec6 x;
    if (profile.isZero() && info.conditionalState(localBias(b), x)) {
      noteMotion(x, true);
      // The line (or, in level flight, the parabola) the filter ends with.
      const Vec3 a = centre ? levelFlightAcceleration(x, *centre) : Vec3::Zero();
      points.resize(times.size());
      for (std::size_t g = 0; g < times.size(); ++g) {
        const double dt = times[g] - info.time();
        points[g] << x.segment<3>(kPos) + x.segment<3>(kVel) * dt + 0.5 * dt * dt * a,
            x.segment<3>(kVel) + dt * a;
      }
    } else if (!profile.isZero()) {
      forward(b, sites, model, smooth.size() == times.size() ? &smooth : nullptr, &points);
      smooth = points;
    }
    forward(b, sites, model, points.empty() ? nullptr : &points, nullptr);
    refresh(b);
    snapshot(b);
  }
};

}  // namespace radreg
