#include "report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "radreg/engine/geometry.hpp"

namespace radreg::cli {
namespace {

using nlohmann::ordered_json;

// Bias values in file units: metres and degrees.
double toFileUnits(Measures m, int k, double v) { return v * componentUnits(m, k).from_engine; }

// Whether a report shows bias component k: the three of every radar, the range gain and the
// time offset only where estimated or, in a simulation, not zero (most radars have none).
bool shown(const BiasMask& estimated, int k, double truth = 0.0) {
  return !isOptionalComponent(k) || estimated[static_cast<std::size_t>(k)] || truth != 0.0;
}

ordered_json polarUnits(Measures m, const std::array<double, kBiasDim>& v, const BiasMask& show) {
  ordered_json j;
  for (int k = 0; k < kBiasDim; ++k)
    if (show[static_cast<std::size_t>(k)]) j[componentUnits(m, k).key] = toFileUnits(m, k, v[k]);
  return j;
}

ordered_json ratios(Measures m, const std::array<double, kBiasDim>& v, const BiasMask& show) {
  ordered_json j;
  for (int k = 0; k < kBiasDim; ++k)
    if (show[static_cast<std::size_t>(k)]) j[std::string(biasComponentName(m, k))] = v[k];
  return j;
}

// The file keys of the components in `estimated`.
ordered_json estimatedKeys(Measures m, const std::array<bool, kBiasDim>& estimated) {
  ordered_json j = ordered_json::array();
  for (int k = 0; k < kBiasDim; ++k)
    if (estimated[static_cast<std::size_t>(k)]) j.push_back(componentUnits(m, k).key);
  return j;
}

// What radar r estimates: its prior's list, or RadarPrior's default without one.
BiasMask estimatesOf(const std::vector<RadarPrior>& priors, std::size_t r) {
  return r < priors.size() ? priors[r].estimate : RadarPrior{}.estimate;
}

// Text shows a range gain in parts per million (1 ppm: 0.1 m at 100 km) and a time offset in
// milliseconds.
const char* textUnit(Measures m, int k) {
  if (k == kRangeGain) return "ppm";
  if (k == kTimeOffset) return "ms";
  return componentUnits(m, k).unit;
}
std::string componentLabel(Measures m, int k) {
  if (k == kRangeGain) return "range gain (ppm)";
  if (k == kTimeOffset) return "time offset (ms)";
  return std::string(biasComponentName(m, k)) + " (" + componentUnits(m, k).unit + ")";
}
double textUnits(Measures m, int k, double v) {
  if (k == kRangeGain) return v * 1e6;
  if (k == kTimeOffset) return v * 1e3;
  return toFileUnits(m, k, v);
}
// Decimals of a component in text: metres, ppm and ms to 0.1, angles to `angle_decimals`.
int textPrecision(Measures m, int k, int angle_decimals) {
  return isOptionalComponent(k) || componentUnits(m, k).from_engine == 1.0 ? 1 : angle_decimals;
}

template <typename F>
std::array<double, kBiasDim> pick(const sim::RadarStats& r, F f) {
  std::array<double, kBiasDim> out{};
  for (int k = 0; k < kBiasDim; ++k) out[k] = f(r.components[k]);
  return out;
}

std::string fmt(double v, int precision = 3) {
  if (!std::isfinite(v)) return std::isnan(v) ? "n/a" : "inf";
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

}  // namespace

namespace {

ordered_json intakeJson(const IntakeCounts& c) {
  ordered_json j = ordered_json::object(), refs = ordered_json::object();
  for (const IntakeCountField& f : kIntakeCounts) (f.reference ? refs : j)[f.name] = c.*f.member;
  j["references"] = std::move(refs);
  return j;
}

// A bias component as reported: angles wrapped to (-180, 180] deg.
double reported(Measures m, int k, double v) {
  const ComponentUnits u = componentUnits(m, k);
  return u.from_engine == 1.0 ? v : wrapAngle(v) * u.from_engine;
}

}  // namespace

namespace {

// The association's scores and counts, and the fused picture, into `j`.
void addAssociationJson(const sim::MonteCarloSummary& s, ordered_json& j) {
  const auto& a = s.association;
  ordered_json pairs = ordered_json::array();
  for (const auto& p : a.pairs)
    pairs.push_back({{"radars", {s.radars[p.a].id, s.radars[p.b].id}},
                     {"precision", p.precision()},
                     {"recall", p.recall()},
                     {"true_links", p.true_links},
                     {"false_links", p.false_links},
                     {"missed_links", p.missed_links}});
  ordered_json conv = nullptr;
  if (a.enabled && std::isfinite(a.convergence_scans)) conv = a.convergence_scans;
  j["association"] = {
      {"mode", association::toString(a.enabled ? a.mode : association::AssociationMode::kTruth)},
      {"front_end", a.enabled},
      {"scored_from_s", a.score_from_s},
      {"pairs", pairs},
      {"convergence_scans", conv}};
  if (a.enabled) {
    const auto& c = a.counts;
    j["association"]["track_reports"] = {{"received", c.received},
                                         {"used", c.used},
                                         {"unassociated", c.unassociated},
                                         {"not_aligned", c.not_aligned},
                                         {"rejected_invalid", c.rejected_invalid},
                                         {"rejected_geometry", c.rejected_geometry},
                                         {"rejected_unknown_radar", c.rejected_unknown_radar},
                                         {"rejected_out_of_order", c.rejected_out_of_order},
                                         {"rejected_duplicate", c.rejected_duplicate},
                                         {"rejected_inconsistent", c.rejected_inconsistent}};
    ordered_json div0 = ordered_json::array();
    for (const auto& d : a.divergences_run0)
      div0.push_back({{"time_s", d.time_s},
                      {"radar", s.radars[static_cast<std::size_t>(d.radar)].id},
                      {"statistic", d.statistic},
                      {"threshold", d.threshold}});
    j["association"]["divergences"] = {
        {"mean_per_run", a.divergences}, {"runs_diverged", a.runs_diverged}, {"run0", div0}};
    j["fused_picture"] = {{"gospa_before", a.gospa_before},
                          {"gospa_after", a.gospa_after},
                          {"duplicates_before", a.duplicates_before},
                          {"duplicates_after", a.duplicates_after}};
  }
}

}  // namespace

ordered_json runJson(const sim::MonteCarloSummary& s) {
  ordered_json j;
  j["scenario"] = s.scenario;
  j["runs"] = s.runs;
  j["seed"] = s.seed;
  j["estimator"] = toString(s.estimator_kind);
  if (s.estimator_kind == sim::EstimatorKind::kPseudo) {
    j["jacobian"] = toString(s.estimator.jacobian);
    j["fusion"] = toString(s.fusion);
  } else {
    j["process_noise"] = s.process_noise;
  }
  j["relinearize"] = s.estimator.relinearize;
  j["status"] = toString(s.status);
  ordered_json radars = ordered_json::array();
  for (const sim::RadarStats& r : s.radars) {
    ordered_json jr;
    jr["id"] = r.id;
    const Measures m = r.measures;
    if (m != Measures::kRangeAzimuthElevation) jr["measures"] = toString(m);
    if (r.estimated != defaultEstimate(Measures::kRangeAzimuthElevation))
      jr["estimated"] = estimatedKeys(m, r.estimated);
    BiasMask show{};
    for (int k = 0; k < kBiasDim; ++k)
      show[static_cast<std::size_t>(k)] = shown(r.estimated, k, r.components[k].truth);
    jr["truth"] = polarUnits(m, pick(r, [](const auto& c) { return c.truth; }), show);
    jr["mean_estimate"] =
        polarUnits(m, pick(r, [](const auto& c) { return c.mean_estimate; }), show);
    jr["rms_error"] = polarUnits(m, pick(r, [](const auto& c) { return c.rms_error; }), show);
    jr["rms_over_sigma"] = ratios(m, pick(r, [](const auto& c) { return c.rms_over_sigma; }), show);
    jr["crlb_over_sigma"] =
        ratios(m, pick(r, [](const auto& c) { return c.crlb_over_sigma; }), show);
    jr["crlb_dynamic_over_sigma"] =
        ratios(m, pick(r, [](const auto& c) { return c.crlb_dynamic_over_sigma; }), show);
    jr["reported_sigma_over_sigma"] =
        ratios(m, pick(r, [](const auto& c) { return c.mean_sigma_over_sigma; }), show);
    jr["applied_fraction"] =
        ratios(m, pick(r, [](const auto& c) { return c.applied_fraction; }), show);
    jr["observable_runs"] =
        ratios(m, pick(r, [](const auto& c) { return double(c.observable_runs); }), show);
    jr["position_rms_m"] = {{"raw", r.position_rms_raw_m},
                            {"compensated", r.position_rms_compensated_m}};
    radars.push_back(jr);
  }
  j["radars"] = radars;
  j["nees"] = {{"mean", s.nees_runs > 0 ? s.nees_mean : NAN},
               {"dof", s.nees_dof},
               {"runs", s.nees_runs},
               {"interval95", {s.nees_interval95.lo, s.nees_interval95.hi}}};
  ordered_json st;
  for (int i = 0; i < kSolveStatusCount; ++i)
    st[toString(static_cast<SolveStatus>(i))] = s.final_status_counts[i];
  j["final_status"] = st;
  ordered_json comps = ordered_json::array();
  for (const sim::ComponentReport& c : s.components) {
    ordered_json ids = ordered_json::array();
    for (RadarIndex r : c.radars) ids.push_back(s.radars[r].id);
    comps.push_back({{"radars", ids}, {"observable", c.observable}});
  }
  j["components"] = comps;
  ordered_json edges = ordered_json::array();
  for (const sim::EdgeReport& e : s.edges)
    edges.push_back({{"radars", {s.radars[e.a].id, s.radars[e.b].id}},
                     {"common_target_scans", e.common_target_scans},
                     {"min_eigenvalue", e.min_eigenvalue}});
  j["edges"] = edges;
  j["warnings"] = s.warnings;
  if (s.consistency.enabled) {
    const auto& c = s.consistency;
    ordered_json rates;
    for (std::size_t r = 0; r < c.suspect_rate.size(); ++r)
      rates[s.radars[r].id] = c.suspect_rate[r];
    ordered_json tests = ordered_json::array();
    for (const graph::EdgeTest& t : c.run0.tests) {
      ordered_json ids = ordered_json::array();
      if (t.kind == graph::EdgeTest::Kind::kCycle) {
        for (RadarIndex r : t.cycle) ids.push_back(s.radars[r].id);
      } else {
        ids = {s.radars[t.a].id, s.radars[t.b].id};
      }
      tests.push_back({{"kind", graph::toString(t.kind)},
                       {"radars", ids},
                       {"pairs", t.pairs},
                       {"chi2", t.chi2},
                       {"dof", t.dof},
                       {"threshold", t.threshold},
                       {"alarm", t.alarm}});
    }
    ordered_json suspects = ordered_json::array();
    for (RadarIndex r : c.run0.suspects) suspects.push_back(s.radars[r].id);
    j["consistency"] = {{"false_alarm_probability", c.alpha},
                        {"alarm_rate", c.alarm_rate},
                        {"suspect_rate", rates},
                        {"run0", {{"tests", tests}, {"suspects", suspects}}}};
  }
  addAssociationJson(s, j);
  if (s.motion.enabled) {
    const sim::MotionConsistencySummary& m = s.motion;
    j["motion_consistency"] = {{"false_alarm_probability", m.alpha},
                               {"rejected_rate", m.flagged_rate},
                               {"mean_chi2_over_dof", m.mean_chi2_over_dof},
                               {"targets_rejected_rate", m.targets_flagged_rate},
                               {"run0",
                                {{"chi2", m.run0.chi2},
                                 {"dof", m.run0.dof},
                                 {"p_value", m.run0.p_value},
                                 {"rejected", m.run0.flagged}}}};
  }
  j["observability"] = {{"condition_median", s.condition_median}, {"rank_min", s.rank_min}};
  j["reports"] = intakeJson(s.intake);
  return j;
}

namespace {

ordered_json radarIds(const std::vector<RadarSite>& sites, const graph::EdgeTest& t) {
  ordered_json ids = ordered_json::array();
  if (t.kind == graph::EdgeTest::Kind::kCycle) {
    for (RadarIndex r : t.cycle) ids.push_back(sites[r].id);
  } else {
    ids = {sites[t.a].id, sites[t.b].id};
  }
  return ids;
}

// The network checks: components, edges, every test, the alarms and what they withhold.
ordered_json networkJson(const std::vector<RadarSite>& sites,
                         const pipeline::NetworkDiagnostics& d) {
  ordered_json comps = ordered_json::array();
  for (int c = 0; c < d.components; ++c) {
    ordered_json ids = ordered_json::array();
    for (std::size_t r = 0; r < sites.size(); ++r)
      if (d.component_of[r] == c) ids.push_back(sites[r].id);
    comps.push_back({{"radars", ids}, {"observable", bool(d.component_observable[c])}});
  }
  ordered_json edges = ordered_json::array();
  for (const graph::EdgeInfo& e : d.edges)
    edges.push_back({{"radars", {sites[e.a].id, sites[e.b].id}},
                     {"common_target_scans", e.common_target_scans},
                     {"min_eigenvalue", e.min_eigenvalue}});
  ordered_json tests = ordered_json::array(), alarms = ordered_json::array();
  for (const graph::EdgeTest& t : d.consistency.tests) {
    ordered_json jt = {{"kind", graph::toString(t.kind)},
                       {"radars", radarIds(sites, t)},
                       {"pairs", t.pairs},
                       {"chi2", t.chi2},
                       {"dof", t.dof},
                       {"threshold", t.threshold},
                       {"alarm", t.alarm}};
    if (std::isfinite(t.time_s)) jt["time_s"] = t.time_s;
    if (t.alarm) alarms.push_back(jt);
    tests.push_back(jt);
  }
  ordered_json suspects = ordered_json::array(), withheld = ordered_json::array();
  for (RadarIndex r : d.consistency.suspects) suspects.push_back(sites[r].id);
  for (RadarIndex r : d.withheld) withheld.push_back(sites[r].id);
  return {{"components", comps},
          {"edges", edges},
          {"consistency", {{"tests", tests}, {"suspects", suspects}}},
          {"alarms", alarms},
          {"withheld", withheld}};
}

std::string networkText(const std::vector<RadarSite>& sites,
                        const pipeline::NetworkDiagnostics& d) {
  std::ostringstream os;
  os << "\nNetwork: " << d.components << (d.components == 1 ? " component" : " components");
  for (int c = 0; c < d.components; ++c) {
    os << (c == 0 ? " (" : "; ");
    for (std::size_t r = 0, n = 0; r < sites.size(); ++r)
      if (d.component_of[r] == c) os << (n++ ? " " : "") << sites[r].id;
    os << (d.component_observable[c] ? ", observable" : ", not fully observable");
  }
  os << "), " << d.edges.size() << " radar-pair edges; checks: " << d.consistency.briefReport(sites)
     << ".\n";
  for (const std::string& line : d.consistency.alarmLines(sites)) os << "  Alarm: " << line << "\n";
  if (!d.withheld.empty()) {
    os << "  Not applied because of the alarms:";
    for (RadarIndex r : d.withheld) os << " " << sites[r].id;
    os << " (docs/model.md sec. 10).\n";
  }
  return os.str();
}

}  // namespace

ordered_json registerJson(const pipeline::Pipeline& p, const BiasEstimate& e,
                          const pipeline::NetworkDiagnostics& diagnostics) {
  ordered_json j;
  j["estimator"] = toString(p.options().estimator.kind);
  if (p.options().estimator.kind == pipeline::EstimatorKind::kPseudo)
    j["fusion"] = toString(p.fusion());
  j["association"] = p.options().direct_labels
                         ? std::string("labels (direct)")
                         : std::string(association::toString(p.options().association.mode));
  j["status"] = toString(e.status);
  if (e.status == SolveStatus::kDiverged) j["diverged"] = p.estimator().divergenceReason();
  ordered_json radars = ordered_json::array();
  const auto& sites = p.network().sites;
  const auto& priors = p.network().priors;
  for (std::size_t r = 0; r < sites.size(); ++r) {
    ordered_json est, sig, applied, observable;
    const BiasMask estimates = estimatesOf(priors, r);
    for (int k = 0; k < kBiasDim; ++k) {
      if (!shown(estimates, k)) continue;
      const int i = kBiasDim * static_cast<int>(r) + k;
      const bool obs = e.observable.size() > static_cast<std::size_t>(i) && e.observable[i];
      const Measures m = sites[r].measures;
      const std::string key = componentUnits(m, k).key;
      const std::string name(biasComponentName(sites[r], k));
      // A component that is not observable has no estimate to report (null).
      est[key] = obs ? ordered_json(reported(m, k, e.mean[i])) : ordered_json(nullptr);
      sig[key] = obs && std::isfinite(e.sigma[i]) ? ordered_json(toFileUnits(m, k, e.sigma[i]))
                                                  : ordered_json(nullptr);
      applied[name] = obs && e.applied[i];
      observable[name] = obs;
    }
    ordered_json jr = {{"id", sites[r].id}};
    if (sites[r].measures != Measures::kRangeAzimuthElevation)
      jr["measures"] = toString(sites[r].measures);
    if (r < priors.size() && (priors[r].reference || priors[r].estimate != RadarPrior{}.estimate)) {
      BiasMask estimated = priors[r].estimate;
      if (priors[r].reference) estimated = {};
      jr["estimated"] = estimatedKeys(sites[r].measures, estimated);
    }
    jr["estimate"] = est;
    jr["sigma"] = sig;
    jr["applied"] = applied;
    jr["observable"] = observable;
    radars.push_back(jr);
  }
  j["radars"] = radars;
  // The goodness of fit (docs/model.md eqs. 22, 33c): null where it is not known.
  const ResidualFit fit = p.estimator().residualFit();
  if (fit.dof > 0.0) {
    const auto num = [](double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(); };
    j["fit"] = {
        {"chi2", num(fit.chi2)}, {"dof", fit.dof}, {"variance_factor", num(fit.chi2 / fit.dof)}};
  }
  if (diagnostics.enabled) j["network"] = networkJson(sites, diagnostics);
  const pipeline::PipelineCounts& c = p.counts();
  ordered_json intake = {{"received", c.received},
                         {"rejected_out_of_order", c.rejected_out_of_order},
                         {"rejected_implausible", c.rejected_implausible}};
  if (p.frontEnd()) {
    const association::FrontEndCounts& f = p.frontEnd()->counts();
    intake["untracked"] = c.untracked;
    intake["tracked"] = c.tracked;
    intake["track_reports"] = {{"received", f.received},
                               {"used", f.used},
                               {"unassociated", f.unassociated},
                               {"not_aligned", f.not_aligned},
                               {"rejected_inconsistent", f.rejected_inconsistent},
                               {"rejected_invalid", f.rejected_invalid},
                               {"rejected_geometry", f.rejected_geometry},
                               {"rejected_unknown_radar", f.rejected_unknown_radar},
                               {"rejected_out_of_order", f.rejected_out_of_order},
                               {"rejected_duplicate", f.rejected_duplicate},
                               {"pending", f.pending}};
    intake["divergences"] = p.frontEnd()->divergences().size();
  }
  intake["estimator"] = intakeJson(p.intake());
  if (c.references_not_used > 0) intake["references_not_used"] = c.references_not_used;
  if (c.rejected_out_of_order_references > 0)
    intake["rejected_out_of_order_references"] = c.rejected_out_of_order_references;
  if (p.options().window_s > 0.0) {
    j["window_s"] = p.options().window_s;
    intake["window_replacements"] = c.window_replacements;
  }
  j["intake"] = intake;
  return j;
}

std::string registerText(const pipeline::Pipeline& p, const BiasEstimate& e,
                         const pipeline::NetworkDiagnostics& diagnostics) {
  std::ostringstream os;
  const auto& sites = p.network().sites;
  os << "Registered " << sites.size() << " radars: estimator "
     << toString(p.options().estimator.kind);
  if (p.options().estimator.kind == pipeline::EstimatorKind::kPseudo)
    os << " (" << toString(p.fusion()) << ")";
  os << ", association "
     << (p.options().direct_labels ? "labels (reports of one time and label are one target)"
                                   : association::toString(p.options().association.mode))
     << "; status " << toString(e.status) << ".\n";
  if (e.status == SolveStatus::kDiverged)
    os << "The estimate is not applied: " << p.estimator().divergenceReason()
       << " (docs/model.md sec. 21).\n";
  os << "\n";
  for (std::size_t r = 0; r < sites.size(); ++r) {
    os << "  " << std::left << std::setw(22) << sites[r].id << std::right << std::setw(11)
       << "estimate" << std::setw(10) << "sigma"
       << "  applied\n";
    const auto& priors = p.network().priors;
    const BiasMask estimates = estimatesOf(priors, r);
    for (int k = 0; k < kBiasDim; ++k) {
      if (!shown(estimates, k)) continue;
      const int i = kBiasDim * static_cast<int>(r) + k;
      const bool obs = e.observable.size() > static_cast<std::size_t>(i) && e.observable[i];
      const Measures m = sites[r].measures;
      const int prec = textPrecision(m, k, 4);
      if (r < priors.size() &&
          (priors[r].reference || !priors[r].estimate[static_cast<std::size_t>(k)])) {
        os << "    " << std::left << std::setw(18) << componentLabel(m, k) << std::right
           << (priors[r].reference ? "  reference (bias-free)\n" : "  not estimated (zero)\n");
        continue;
      }
      os << "    " << std::left << std::setw(18) << componentLabel(m, k) << std::right
         << std::setw(11)
         << (obs ? fmt(isOptionalComponent(k) ? textUnits(m, k, e.mean[i])
                                              : reported(m, k, e.mean[i]),
                       prec)
                 : "unobservable")
         << std::setw(10) << (obs ? fmt(textUnits(m, k, e.sigma[i]), prec) : "-") << std::setw(9)
         << (obs && e.applied[i] ? "yes" : "no") << "\n";
    }
  }
  const ResidualFit fit = p.estimator().residualFit();
  if (fit.dof > 0.0 && std::isfinite(fit.chi2))
    os << "\nFit: residual chi-square " << fit.chi2 << " for " << fit.dof
       << " degrees of freedom (variance factor " << fit.chi2 / fit.dof
       << "; 1 when the reports fit the model and their sigmas).\n";
  if (diagnostics.enabled) os << networkText(sites, diagnostics);
  const pipeline::PipelineCounts& c = p.counts();
  os << "\nReports: " << c.received << " received";
  if (c.rejected_out_of_order) os << ", " << c.rejected_out_of_order << " out of time order";
  if (c.rejected_implausible)
    os << ", " << c.rejected_implausible
       << " rejected as no measurement (beyond the radar's max_range_m, or an azimuth or height no "
          "radar reports)";
  if (c.rejected_out_of_order_references)
    os << ", " << c.rejected_out_of_order_references << " reference positions out of time order";
  if (p.frontEnd()) {
    const association::FrontEndCounts& f = p.frontEnd()->counts();
    os << "; " << c.tracked << " in confirmed local tracks, " << c.untracked
       << " not (clutter, or tracks still forming).\nTrack reports: " << f.received << " received, "
       << f.used << " used, " << f.unassociated << " unassociated, " << f.not_aligned
       << " not aligned, " << f.rejected() << " rejected";
    if (!p.frontEnd()->divergences().empty())
      os << "; the joint loop diverged " << p.frontEnd()->divergences().size()
         << " times and restarted from the prior";
  }
  os << ".\nEstimator: " << p.intake().summary() << ".\n";
  return os.str();
}

ordered_json geometryJson(const sim::Scenario& sc) {
  ordered_json radars = ordered_json::array();
  for (const sim::RadarSpec& r : sc.radars) {
    ordered_json jr = {{"id", r.id},
                       {"position_m", {r.position[0], r.position[1], r.position[2]}},
                       {"reference", r.reference}};
    if (std::isfinite(r.max_range_m)) jr["max_range_m"] = r.max_range_m;
    radars.push_back(jr);
  }
  ordered_json targets = ordered_json::array();
  const int scans = sc.numScans();
  const int step = std::max(1, scans / 20);
  for (const sim::TargetSpec& t : sc.targets) {
    ordered_json track = ordered_json::array();
    for (int k = 0; k < scans; k += step) {
      const Vec3 p = t.positionAt(sc.scanTime(k));
      track.push_back({p[0], p[1], p[2]});
    }
    const Vec3 p = t.positionAt(sc.scanTime(scans - 1));
    track.push_back({p[0], p[1], p[2]});
    targets.push_back({{"id", t.id}, {"track_m", track}});
  }
  return {{"scenario", sc.name}, {"radars", radars}, {"targets", targets}};
}

ordered_json registerGeometryJson(const pipeline::Pipeline& p, const BiasEstimate& e,
                                  const std::vector<Report>& plots) {
  ordered_json radars = ordered_json::array();
  const auto& sites = p.network().sites;
  for (std::size_t r = 0; r < sites.size(); ++r)
    radars.push_back(
        {{"id", sites[r].id},
         {"position_m", {sites[r].position[0], sites[r].position[1], sites[r].position[2]}},
         {"reference", r < p.network().priors.size() && p.network().priors[r].reference}});
  ordered_json points = ordered_json::array();
  for (const Report& rep : plots) {
    const Vec3 q =
        commonFromPolar(sites[static_cast<std::size_t>(rep.radar)], p.compensate(rep, e));
    if (q.allFinite()) points.push_back({q[0], q[1]});
  }
  return {{"radars", radars}, {"plots_m", points}};
}

ordered_json boundJson(const sim::Scenario& sc, const sim::Bounds& b) {
  ordered_json j;
  j["scenario"] = sc.name;
  j["static_status"] = toString(b.static_status);
  j["dynamic_status"] = toString(b.dynamic_status);
  ordered_json radars = ordered_json::array();
  for (std::size_t r = 0; r < sc.radars.size(); ++r) {
    std::array<double, kBiasDim> st{}, dy{}, st_s{}, dy_s{};
    const BiasVec scale = biasScale(sc.radars[r].sigma);
    BiasMask show{};
    for (int k = 0; k < kBiasDim; ++k) {
      const int i = kBiasDim * static_cast<int>(r) + k;
      st[k] = b.static_sigma[i];
      dy[k] = b.dynamic_sigma[i];
      st_s[k] = st[k] / scale[k];
      dy_s[k] = dy[k] / scale[k];
      show[static_cast<std::size_t>(k)] = shown(sc.radars[r].estimate, k, sc.radars[r].bias[k]);
    }
    const Measures m = sc.radars[r].measures;
    radars.push_back({{"id", sc.radars[r].id},
                      {"crlb_sigma", polarUnits(m, st, show)},
                      {"crlb_dynamic_sigma", polarUnits(m, dy, show)},
                      {"crlb_over_sigma", ratios(m, st_s, show)},
                      {"crlb_dynamic_over_sigma", ratios(m, dy_s, show)}});
  }
  j["radars"] = radars;
  return j;
}

namespace {
std::string methodText(const sim::MonteCarloSummary& s) {
  std::ostringstream os;
  if (s.estimator_kind == sim::EstimatorKind::kDynamic) {
    os << "dynamic: a constant-velocity information filter per target, process noise "
       << s.process_noise;
  } else if (s.estimator_kind == sim::EstimatorKind::kAskf) {
    os << "augmented-state Kalman filter over all targets and biases, process noise "
       << s.process_noise;
  } else {
    os << (s.fusion == sim::Fusion::kPairwise
               ? "pseudo-measurements z1 - z2"
               : "network fusion '" + std::string(toString(s.fusion)) + "'")
       << ", Jacobian at the "
       << (s.estimator.jacobian == JacobianPoint::kFused ? "fused position" : "measured report")
       << (s.estimator.relinearize ? ", re-linearised" : ", linearised at zero bias");
  }
  return os.str();
}
}  // namespace

std::string runText(const sim::Scenario& sc, const sim::MonteCarloSummary& s) {
  std::ostringstream os;
  os << "Scenario " << s.scenario << ": " << sc.radars.size() << " radars, " << sc.targets.size()
     << " targets, " << sc.numScans() << " scans of " << sc.period_s << " s.\n";
  bool heights = false, gains = false, offsets = false;
  for (const sim::RadarSpec& r : sc.radars) {
    heights = heights || r.measures == Measures::kRangeAzimuthHeight;
    gains = gains || r.estimated(kRangeGain);
    offsets = offsets || r.estimated(kTimeOffset);
  }
  const char* extra = gains && offsets ? " (and range gains and time offsets where listed)"
                      : gains          ? " (and range gains where listed)"
                      : offsets        ? " (and time offsets where listed)"
                                       : "";
  os << "Estimated the range, azimuth and " << (heights ? "elevation or height" : "elevation")
     << " biases" << extra
     << " of every radar from the targets they "
        "share\n("
     << methodText(s) << "), over " << s.runs << " Monte Carlo runs with seed " << s.seed
     << ".\n\n";
  os << "How good: RMS error of the final estimate over the runs, in units of the radar's noise\n"
        "sigma, beside the Cramer-Rao bound (the smallest error any unbiased estimator can reach\n"
        "from the same reports; 'dynamic' if the targets' motion is also used, which\n"
        "--estimator dynamic reaches).\n";
  for (std::size_t ri = 0; ri < s.radars.size(); ++ri) {
    const sim::RadarStats& r = s.radars[ri];
    const bool reference = ri < sc.radars.size() && sc.radars[ri].reference;
    os << "\n  " << std::left << std::setw(18) << r.id << std::right << std::setw(10) << "true"
       << std::setw(11) << "estimate" << std::setw(11) << "RMS error" << std::setw(9) << "bound"
       << std::setw(10) << "dynamic" << std::setw(10) << "applied\n";
    for (int k = 0; k < kBiasDim; ++k) {
      const sim::ComponentStats& c = r.components[k];
      if (!shown(r.estimated, k, c.truth)) continue;
      const double f = textUnits(r.measures, k, 1.0);
      const int prec = textPrecision(r.measures, k, 3);
      const std::string label = componentLabel(r.measures, k);
      if (!r.estimated[static_cast<std::size_t>(k)]) {
        os << "    " << std::left << std::setw(16) << label << std::right << std::setw(10)
           << fmt(c.truth * f, prec)
           << (reference ? "   reference (bias-free)\n" : "   not estimated (zero)\n");
        continue;
      }
      os << "    " << std::left << std::setw(16) << label << std::right << std::setw(10)
         << fmt(c.truth * f, prec) << std::setw(11) << fmt(c.mean_estimate * f, prec)
         << std::setw(11) << fmt(c.rms_over_sigma, 2) << std::setw(9) << fmt(c.crlb_over_sigma, 2)
         << std::setw(10) << fmt(c.crlb_dynamic_over_sigma, 2) << std::setw(8)
         << fmt(100.0 * c.applied_fraction, 0) << "%\n";
    }
    os << "    position error of its reports against truth: " << fmt(r.position_rms_raw_m, 1)
       << " m raw, " << fmt(r.position_rms_compensated_m, 1) << " m after compensation\n";
  }
  os << "('applied': share of runs in which the estimate was precise and significant enough to\n"
        "be removed from the reports; an estimate that could make them worse is not applied.)\n";
  os << "\nConsistency: ";
  if (s.nees_runs > 0) {
    os << "mean NEES " << fmt(s.nees_mean, 2) << " for " << s.nees_dof
       << " degrees of freedom, 95% interval [" << fmt(s.nees_interval95.lo, 2) << ", "
       << fmt(s.nees_interval95.hi, 2) << "]: "
       << (s.nees_interval95.contains(s.nees_mean)
               ? "the reported uncertainty matches the actual error."
               : "the reported uncertainty does NOT match the actual error.")
       << "\n";
  } else {
    os << "no run was fully observable, so no NEES.\n";
  }
  if (s.components.size() > 1) {
    os << "The radars form " << s.components.size()
       << " separate groups with no common targets (each its own problem):";
    for (const sim::ComponentReport& c : s.components) {
      os << " {";
      for (std::size_t i = 0; i < c.radars.size(); ++i)
        os << (i ? " " : "") << s.radars[c.radars[i]].id;
      os << "}" << (c.observable ? "" : " not observable");
    }
    os << "\n";
  }
  if (s.motion.enabled) {
    const auto& m = s.motion;
    os << "Motion model (targets' reports against the fitted tracks, chi-square test at " << m.alpha
       << "): rejected in " << fmt(100.0 * m.flagged_rate, 1) << "% of runs, mean chi2/dof "
       << fmt(m.mean_chi2_over_dof, 3)
       << (m.flagged_rate > 2.0 * m.alpha + 0.05
               ? ": the assumed process noise is too small for how the targets fly.\n"
               : ".\n");
  }
  if (s.consistency.enabled) {
    const auto& c = s.consistency;
    os << "Consistency of the radar pairs with the network solution: an alarm in "
       << fmt(100.0 * c.alarm_rate, 1) << "% of runs (false-alarm probability " << c.alpha
       << " per run)";
    for (std::size_t r = 0; r < c.suspect_rate.size(); ++r)
      if (c.suspect_rate[r] > 0.0)
        os << "; " << s.radars[r].id << " named suspect in " << fmt(100.0 * c.suspect_rate[r], 1)
           << "%";
    os << ".\n";
  }
  if (s.association.enabled) {
    const auto& a = s.association;
    os << "Association (" << association::toString(a.mode) << ", scored from "
       << fmt(a.score_from_s, 0) << " s):";
    for (const auto& p : a.pairs)
      os << " " << s.radars[p.a].id << "-" << s.radars[p.b].id << " precision "
         << fmt(100.0 * p.precision(), 2) << "% recall " << fmt(100.0 * p.recall(), 2) << "%;";
    os << " converged after " << fmt(a.convergence_scans, 0) << " scans.\n";
    os << "Fused picture: GOSPA " << fmt(a.gospa_before, 0) << " m before registration, "
       << fmt(a.gospa_after, 0) << " m after; duplicate tracks " << fmt(a.duplicates_before, 1)
       << " before, " << fmt(a.duplicates_after, 1) << " after (mean per scan).\n";
    os << "Track reports: " << a.counts.received << " received, " << a.counts.used << " used, "
       << a.counts.unassociated << " unassociated, " << a.counts.not_aligned << " not aligned, "
       << a.counts.rejected() << " rejected.\n";
    if (a.runs_diverged > 0) {
      os << "Divergence: in " << a.runs_diverged << " of " << s.runs
         << " runs the bias solution left its prior (" << fmt(a.divergences, 2)
         << " times per run); the loop restarted from the prior each time.";
      if (!a.divergences_run0.empty())
        os << " Run 0: first at " << fmt(a.divergences_run0.front().time_s, 0) << " s, "
           << s.radars[static_cast<std::size_t>(a.divergences_run0.front().radar)].id << " at "
           << fmt(a.divergences_run0.front().statistic, 1) << " (threshold "
           << fmt(a.divergences_run0.front().threshold, 1) << ").";
      os << "\n";
    }
  }
  for (const std::string& w : s.warnings) os << "Warning: " << w << ".\n";
  os << "Observability: information rank " << s.rank_min << " of " << s.nees_dof
     << " at worst, median condition " << fmt(s.condition_median, 0)
     << " (noise-normalised; large means some combination of biases is weakly seen).\n";
  if (s.status == sim::MonteCarloStatus::kDiverged)
    os << "Status diverged: in "
       << s.final_status_counts[static_cast<std::size_t>(SolveStatus::kDiverged)]
       << " runs the final estimate failed the divergence guard (docs/model.md sec. 21) and "
          "nothing was applied.\n";
  else if (s.status != sim::MonteCarloStatus::kOk)
    os << "Status " << toString(s.status)
       << ": components that are not observable were neither reported nor applied.\n";
  os << "Reports: " << s.intake.summary() << ".\n";
  return os.str();
}

std::string boundText(const sim::Scenario& sc, const sim::Bounds& b) {
  std::ostringstream os;
  os << "Cramer-Rao bounds for " << sc.name << " (std of any unbiased estimate, in units of "
     << "the radar's noise sigma)\n  static: target position free at every scan ("
     << toString(b.static_status) << "); dynamic: "
     << (sc.manoeuvres() ? "the targets' motion model with their true process noise, on their "
                           "nominal paths (a posterior bound; "
                         : "constant-velocity targets (")
     << toString(b.dynamic_status) << ")\n";
  for (std::size_t r = 0; r < sc.radars.size(); ++r) {
    os << "  " << sc.radars[r].id << "\n";
    const BiasVec scale = biasScale(sc.radars[r].sigma);
    for (int k = 0; k < kBiasDim; ++k) {
      if (!shown(sc.radars[r].estimate, k, sc.radars[r].bias[k])) continue;
      const int i = kBiasDim * static_cast<int>(r) + k;
      const Measures m = sc.radars[r].measures;
      const std::string unit = textUnit(m, k);
      os << "    " << std::left << std::setw(10) << biasComponentName(m, k) << std::right
         << " static " << fmt(b.static_sigma[i] / scale[k]) << " ("
         << fmt(textUnits(m, k, b.static_sigma[i]), 4) << " " << unit << ")   dynamic "
         << fmt(b.dynamic_sigma[i] / scale[k]) << " ("
         << fmt(textUnits(m, k, b.dynamic_sigma[i]), 4) << " " << unit << ")\n";
    }
  }
  return os.str();
}

std::string timeSeriesCsv(const sim::MonteCarloSummary& summary) {
  std::ostringstream csv;
  csv << "time_s";
  for (const auto& r : summary.radars)
    for (int k = 0; k < kBiasDim; ++k)
      csv << "," << r.id << "_" << biasComponentName(r.measures, k) << "_rms_over_sigma";
  csv << "\n";
  for (int s = 0; s < summary.rms_over_sigma_series.rows(); ++s) {
    csv << summary.scan_times_s[s];
    for (int i = 0; i < summary.rms_over_sigma_series.cols(); ++i) {
      const double v = summary.rms_over_sigma_series(s, i);
      csv << ",";
      if (std::isfinite(v)) csv << v;
    }
    csv << "\n";
  }
  return csv.str();
}

}  // namespace radreg::cli
