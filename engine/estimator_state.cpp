// Each estimator's saved state as a tree (state_node.hpp), written and read by the estimator
// itself: saveState() is its State as named values, restoreState() reads them back and hands
// the State to restore(), which checks that it fits the network (docs/formats.md, "State").
#include <cmath>
#include <limits>

#include "radreg/engine/askf_estimator.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/engine/state_node.hpp"

namespace radreg {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A time not known yet (before the first scan) is null.
StateNode timeNode(double t) { return std::isfinite(t) ? StateNode(t) : StateNode(); }

// A state that may not be determined yet (NaN) is null.
StateNode maybeNode(const VecX& v) { return v.allFinite() ? StateNode::of(v) : StateNode(); }

void checkType(const StateReader& r, const char* kind) {
  if (!r.node().isObject() || !r.has("type")) r.fail("must be an object with a type");
  const std::string type = r.at("type").string();
  if (type != kind) r.at("type").fail("must be '" + std::string(kind) + "', got '" + type + "'");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The two-radar estimator.

StateNode PairwiseEstimator::saveState() const {
  const State s = state();
  StateNode j =
      StateNode::object({{"type", stateKind()},
                         {"Y", StateNode::of(MatX(s.Y))},
                         {"y", StateNode::of(VecX(s.y))},
                         {"measurements", s.measurements},
                         {"linearization_point", StateNode::of(VecX(s.linearization_point))},
                         {"intake", intakeNode(s.intake)}});
  if (!std::isnan(s.cost)) j.set("cost", s.cost);
  return j;
}

void PairwiseEstimator::restoreState(const StateReader& r) {
  checkType(r, stateKind());
  r.object({"type", "Y", "y", "measurements", "linearization_point", "intake"}, {"cost"});
  State s;
  constexpr int d = 2 * kBiasDim;
  s.Y = r.at("Y").matrix(d, d);
  s.y = r.at("y").fixed<d>();
  s.measurements = r.at("measurements").integer();
  s.linearization_point = r.at("linearization_point").fixed<d>();
  s.intake = readIntake(r.at("intake"));
  // States written before the residual test have no cost: it stays not known (NaN).
  s.cost = r.has("cost") ? r.at("cost").number() : kNaN;
  restore(s);
}

// ---------------------------------------------------------------------------------------------
// The network estimator.

StateNode NetworkEstimator::saveState() const {
  const State s = state();
  StateNode units = StateNode::Array{};
  for (const LocalInformation& li : s.units) units.push(localNode(li));
  return StateNode::object(
      {{"type", stateKind()},
       {"units", std::move(units)},
       {"linearization_point", StateNode::of(s.linearization_point)},
       {"trace", s.trace},
       {"last_trace", s.last_trace},
       {"trace_at_solve", s.trace_at_solve},
       {"intake", intakeNode(s.intake)},
       {"batch", StateNode::object({{"pipelined", s.batch.pipelined},
                                    {"re_evaluated", s.batch.re_evaluated},
                                    {"grouped_ahead", s.batch.grouped_ahead}})}});
}

void NetworkEstimator::restoreState(const StateReader& r) {
  checkType(r, stateKind());
  r.object({"type", "units", "linearization_point", "trace", "last_trace", "trace_at_solve",
            "intake", "batch"});
  State s;
  const StateReader units = r.at("units");
  for (std::size_t i = 0, n = units.size(); i < n; ++i) s.units.push_back(readLocal(units.at(i)));
  s.linearization_point = r.at("linearization_point").vector();
  s.trace = r.at("trace").number();
  s.last_trace = r.at("last_trace").number();
  s.trace_at_solve = r.at("trace_at_solve").number();
  s.intake = readIntake(r.at("intake"));
  const StateReader b = r.at("batch");
  b.object({"pipelined", "re_evaluated", "grouped_ahead"});
  s.batch.pipelined = b.at("pipelined").integer();
  s.batch.re_evaluated = b.at("re_evaluated").integer();
  s.batch.grouped_ahead = b.at("grouped_ahead").integer();
  restore(s);
}

// ---------------------------------------------------------------------------------------------
// The dynamic estimator.

namespace {

StateNode targetNode(const DynamicEstimator::TargetState& t) {
  StateNode obs = StateNode::Array{};
  for (const auto& o : t.observations)
    obs.push(StateNode::Array{o.radar, o.value[0], o.value[1], o.value[2], o.var});
  StateNode smooth = StateNode::Array{};
  for (const Vec6& p : t.smooth) smooth.push(maybeNode(p));
  return StateNode::object(
      {{"label", t.label},
       {"observations", std::move(obs)},
       {"times", StateNode::list(t.times)},
       {"starts", StateNode::list(t.starts)},
       {"filter", StateNode::object({{"A", StateNode::of(t.filter.A)},
                                     {"radars", StateNode::list(t.filter.radars)},
                                     {"time_s", t.filter.time_s},
                                     {"observations", t.filter.observations}})},
       {"local", localNode(t.local)},
       {"lin_radars", StateNode::list(t.lin_radars)},
       {"lin_b", StateNode::of(t.lin_b)},
       {"state", maybeNode(t.state)},
       {"has_state", t.has_state},
       {"smooth", std::move(smooth)}});
}

DynamicEstimator::TargetState readTarget(const StateReader& t) {
  t.object({"label", "observations", "times", "starts", "filter", "local", "lin_radars", "lin_b",
            "state", "has_state", "smooth"});
  DynamicEstimator::TargetState ts;
  ts.label = t.at("label").unsignedInteger();
  const StateReader obs = t.at("observations");
  for (std::size_t k = 0, m = obs.size(); k < m; ++k) {
    const StateReader o = obs.at(k);
    if (o.size() != 5) o.fail("must be [radar, value0, value1, value2, variance]");
    DynamicEstimator::TargetState::Observation ob;
    ob.radar = static_cast<RadarIndex>(
        o.at(std::size_t{0}).smallInt(-1, std::numeric_limits<RadarIndex>::max()));
    ob.value = Vec3(o.at(1).number(), o.at(2).number(), o.at(3).number());
    ob.var = o.at(4).number();
    ts.observations.push_back(ob);
  }
  ts.times = t.at("times").list<double>(&StateReader::number);
  const StateReader starts = t.at("starts");
  for (std::size_t k = 0, m = starts.size(); k < m; ++k)
    ts.starts.push_back(static_cast<std::uint32_t>(
        starts.at(k).smallInt(0, std::numeric_limits<std::int32_t>::max())));
  const StateReader f = t.at("filter");
  f.object({"A", "radars", "time_s", "observations"});
  ts.filter.A = f.at("A").matrix();
  ts.filter.radars = f.at("radars").radars();
  ts.filter.time_s = f.at("time_s").number();
  ts.filter.observations = f.at("observations").integer();
  ts.local = readLocal(t.at("local"));
  ts.lin_radars = t.at("lin_radars").radars();
  ts.lin_b = t.at("lin_b").vector();
  ts.has_state = t.at("has_state").boolean();
  ts.state = t.at("state").node().isNull() && !ts.has_state ? Vec6::Constant(kNaN)
                                                            : t.at("state").fixed<6>();
  const StateReader sm = t.at("smooth");
  for (std::size_t k = 0, m = sm.size(); k < m; ++k)
    ts.smooth.push_back(sm.at(k).node().isNull() ? Vec6::Constant(kNaN) : sm.at(k).fixed<6>());
  return ts;
}

}  // namespace

StateNode DynamicEstimator::saveState() const {
  const State d = state();
  StateNode targets = StateNode::Array{};
  for (const auto& t : d.targets) targets.push(targetNode(t));
  return StateNode::object(
      {{"type", stateKind()},
       {"targets", std::move(targets)},
       {"retired", StateNode::object({{"Y", StateNode::of(d.retired.Y)},
                                      {"y", StateNode::of(d.retired.y)},
                                      {"measurements", d.retired.measurements}})},
       {"retired_targets", d.retired_targets},
       {"retired_for_limit", d.retired_for_limit},
       {"label_splits", d.label_splits},
       {"retired_chi2", d.retired_chi2},
       {"retired_dof", d.retired_dof},
       {"retired_tested", d.retired_tested},
       {"retired_flagged", d.retired_flagged},
       {"linearization_point", StateNode::of(d.linearization_point)},
       {"intake", intakeNode(d.intake)},
       {"replays", d.replays},
       {"last_time_s", timeNode(d.last_time_s)},
       {"divergence", StateNode::object({{"step_alarms", d.divergence.step_alarms},
                                         {"residual_alarms", d.divergence.residual_alarms},
                                         {"hold_sigma", StateNode::of(d.divergence.hold_sigma)},
                                         {"last_mean", StateNode::of(d.divergence.last_mean)},
                                         {"last_sigma", StateNode::of(d.divergence.last_sigma)},
                                         {"reason", d.divergence.reason}})}});
}

void DynamicEstimator::restoreState(const StateReader& r) {
  checkType(r, stateKind());
  r.object({"type", "targets", "retired", "retired_targets", "retired_chi2", "retired_dof",
            "retired_tested", "retired_flagged", "linearization_point", "intake", "replays",
            "last_time_s"},
           {"divergence", "retired_for_limit", "label_splits"});
  State s;
  const StateReader targets = r.at("targets");
  for (std::size_t i = 0, n = targets.size(); i < n; ++i)
    s.targets.push_back(readTarget(targets.at(i)));
  const StateReader ret = r.at("retired");
  ret.object({"Y", "y", "measurements"});
  s.retired.Y = ret.at("Y").matrix();
  s.retired.y = ret.at("y").vector();
  s.retired.measurements = ret.at("measurements").integer();
  s.retired_targets = r.at("retired_targets").integer();
  // States written before the open-target limit have none.
  if (r.has("retired_for_limit")) s.retired_for_limit = r.at("retired_for_limit").integer();
  if (r.has("label_splits")) s.label_splits = r.at("label_splits").integer();
  s.retired_chi2 = r.at("retired_chi2").number();
  s.retired_dof = r.at("retired_dof").number();
  s.retired_tested = r.at("retired_tested").smallInt(0, std::numeric_limits<int>::max());
  s.retired_flagged = r.at("retired_flagged").smallInt(0, std::numeric_limits<int>::max());
  s.linearization_point = r.at("linearization_point").vector();
  s.intake = readIntake(r.at("intake"));
  s.replays = r.at("replays").integer();
  s.last_time_s = r.at("last_time_s").time();
  if (r.has("divergence")) {  // states written before the guard have none
    const StateReader g = r.at("divergence");
    g.object({"step_alarms", "residual_alarms", "hold_sigma", "last_mean", "last_sigma", "reason"});
    s.divergence.step_alarms = g.at("step_alarms").integer();
    s.divergence.residual_alarms = g.at("residual_alarms").integer();
    s.divergence.hold_sigma = g.at("hold_sigma").vector();
    s.divergence.last_mean = g.at("last_mean").vector();
    s.divergence.last_sigma = g.at("last_sigma").vector();
    s.divergence.reason = g.at("reason").string();
  }
  restore(s);
}

// ---------------------------------------------------------------------------------------------
// The augmented-state Kalman filter.

namespace {

StateNode reportNode(const Report& r) {
  return StateNode::Array{r.radar, r.target, r.polar[0], r.polar[1], r.polar[2], r.extra_sigma_m};
}

Report readReport(const StateReader& o) {
  if (o.size() != 6) o.fail("must be [radar, target, value0, value1, value2, extra_sigma_m]");
  Report r;
  r.radar = static_cast<RadarIndex>(
      o.at(std::size_t{0}).smallInt(0, std::numeric_limits<RadarIndex>::max()));
  r.target = o.at(1).unsignedInteger();
  r.polar = Vec3(o.at(2).number(), o.at(3).number(), o.at(4).number());
  r.extra_sigma_m = o.at(5).number();
  return r;
}

StateNode scanNode(const AskfEstimator::State::ScanRecord& s) {
  StateNode reports = StateNode::Array{};
  for (const Report& r : s.reports) reports.push(reportNode(r));
  StateNode j = StateNode::object(
      {{"time_s", s.time_s}, {"reports", std::move(reports)}, {"p0", StateNode::of(VecX(s.p0))}});
  if (s.reference)
    j.set("reference", StateNode::object({{"target", s.reference->target},
                                          {"position", StateNode::of(VecX(s.reference->position))},
                                          {"sigma_m", s.reference->sigma_m}}));
  return j;
}

AskfEstimator::State::ScanRecord readScan(const StateReader& r) {
  r.object({"time_s", "reports", "p0"}, {"reference"});
  AskfEstimator::State::ScanRecord s;
  s.time_s = r.at("time_s").number();
  const StateReader reports = r.at("reports");
  for (std::size_t i = 0, n = reports.size(); i < n; ++i)
    s.reports.push_back(readReport(reports.at(i)));
  s.p0 = r.at("p0").fixed<3>();
  if (r.has("reference")) {
    const StateReader f = r.at("reference");
    f.object({"target", "position", "sigma_m"});
    ReferenceReport ref;
    ref.target = f.at("target").unsignedInteger();
    ref.position = f.at("position").fixed<3>();
    ref.sigma_m = f.at("sigma_m").number();
    s.reference = ref;
  }
  return s;
}

}  // namespace

StateNode AskfEstimator::saveState() const {
  const State s = state();
  StateNode targets = StateNode::Array{};
  for (const State::Target& t : s.targets) {
    StateNode scans = StateNode::Array{};
    for (const auto& rec : t.scans) scans.push(scanNode(rec));
    targets.push(StateNode::object({{"label", t.label},
                                    {"offset", t.offset},
                                    {"time_s", t.time_s},
                                    {"x0", StateNode::of(VecX(t.x0))},
                                    {"scans", std::move(scans)}}));
  }
  return StateNode::object({{"type", stateKind()},
                            {"targets", std::move(targets)},
                            {"x", StateNode::of(s.x)},
                            {"P", StateNode::of(s.P)},
                            {"A", StateNode::of(s.A)},
                            {"linearization_point", StateNode::of(s.linearization_point)},
                            {"measurements", s.measurements},
                            {"rebuilds", s.rebuilds},
                            {"intake", intakeNode(s.intake)},
                            {"last_time_s", timeNode(s.last_time_s)}});
}

void AskfEstimator::restoreState(const StateReader& r) {
  checkType(r, stateKind());
  r.object({"type", "targets", "x", "P", "A", "linearization_point", "measurements", "rebuilds",
            "intake", "last_time_s"});
  State s;
  const StateReader targets = r.at("targets");
  for (std::size_t i = 0, n = targets.size(); i < n; ++i) {
    const StateReader t = targets.at(i);
    t.object({"label", "offset", "time_s", "x0", "scans"});
    State::Target st;
    st.label = t.at("label").unsignedInteger();
    st.offset = t.at("offset").smallInt(0, std::numeric_limits<int>::max());
    st.time_s = t.at("time_s").number();
    st.x0 = t.at("x0").fixed<6>();
    const StateReader scans = t.at("scans");
    for (std::size_t k = 0, m = scans.size(); k < m; ++k) st.scans.push_back(readScan(scans.at(k)));
    s.targets.push_back(std::move(st));
  }
  s.x = r.at("x").vector();
  // An empty matrix is an empty array: zero rows.
  s.P = r.at("P").size() == 0 ? MatX() : r.at("P").matrix();
  s.A = r.at("A").size() == 0 ? MatX() : r.at("A").matrix();
  s.linearization_point = r.at("linearization_point").vector();
  s.measurements = r.at("measurements").integer();
  s.rebuilds = r.at("rebuilds").integer();
  s.intake = readIntake(r.at("intake"));
  s.last_time_s = r.at("last_time_s").time();
  restore(s);
}

}  // namespace radreg
