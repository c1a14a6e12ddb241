// The CLI's reports of Monte Carlo runs and bounds: `run --json` and its text, `bound`, the
// map's geometry and the time series.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "detail/units.hpp"
#include "radreg/report/report.hpp"

namespace radreg::report {

using namespace units;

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

// One radar's statistics over the runs (file units; ratios to its noise sigma).
ordered_json runRadarJson(const sim::RadarStats& r) {
  ordered_json jr;
  jr["id"] = r.id;
  const Measures m = r.measures;
  if (m != Measures::kRangeAzimuthElevation) jr["measures"] = toString(m);
  if (r.estimated != defaultEstimate(Measures::kRangeAzimuthElevation))
    jr["estimated"] = estimatedKeys(m, r.estimated);
  BiasMask show{};
  for (int k = 0; k < kBiasDim; ++k)
    show[static_cast<std::size_t>(k)] = shown(m, r.estimated, k, r.components[k].truth);
  jr["truth"] = polarUnits(m, pick(r, [](const auto& c) { return c.truth; }), show);
  jr["mean_estimate"] = polarUnits(m, pick(r, [](const auto& c) { return c.mean_estimate; }), show);
  jr["rms_error"] = polarUnits(m, pick(r, [](const auto& c) { return c.rms_error; }), show);
  jr["rms_over_sigma"] = ratios(m, pick(r, [](const auto& c) { return c.rms_over_sigma; }), show);
  jr["crlb_over_sigma"] = ratios(m, pick(r, [](const auto& c) { return c.crlb_over_sigma; }), show);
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
  return jr;
}

// The network checks over the runs, and run 0's tests.
ordered_json runConsistencyJson(const sim::MonteCarloSummary& s) {
  const auto& c = s.consistency;
  ordered_json rates;
  for (std::size_t r = 0; r < c.suspect_rate.size(); ++r) rates[s.radars[r].id] = c.suspect_rate[r];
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
  return {{"false_alarm_probability", c.alpha},
          {"alarm_rate", c.alarm_rate},
          {"suspect_rate", rates},
          {"run0", {{"tests", tests}, {"suspects", suspects}}}};
}

// Run 0's radar graph: its components and edges, into `j`.
void addGraphJson(const sim::MonteCarloSummary& s, ordered_json& j) {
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
  for (const sim::RadarStats& r : s.radars) radars.push_back(runRadarJson(r));
  j["radars"] = radars;
  j["nees"] = {{"mean", s.nees_runs > 0 ? s.nees_mean : NAN},
               {"dof", s.nees_dof},
               {"runs", s.nees_runs},
               {"interval95", {s.nees_interval95.lo, s.nees_interval95.hi}}};
  ordered_json st;
  for (int i = 0; i < kSolveStatusCount; ++i)
    st[toString(static_cast<SolveStatus>(i))] = s.final_status_counts[i];
  j["final_status"] = st;
  addGraphJson(s, j);
  j["warnings"] = s.warnings;
  if (s.consistency.enabled) j["consistency"] = runConsistencyJson(s);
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

ordered_json boundJson(const sim::Scenario& sc, const sim::Bounds& b) {
  ordered_json j;
  j["scenario"] = sc.name;
  j["static_status"] = toString(b.static_status);
  j["dynamic_status"] = toString(b.dynamic_status);
  ordered_json radars = ordered_json::array();
  // Every site the registration is told of: the radars and an atmosphere block.
  const std::vector<RadarSite> sites = sc.sites();
  const std::vector<RadarPrior> priors = sc.priors();
  const VecX truth = sc.trueBias();
  for (std::size_t r = 0; r < sites.size(); ++r) {
    std::array<double, kBiasDim> st{}, dy{}, st_s{}, dy_s{};
    const BiasVec scale = biasScale(sites[r]);
    const Measures m = sites[r].measures;
    BiasMask show{};
    for (int k = 0; k < kBiasDim; ++k) {
      const int i = kBiasDim * static_cast<int>(r) + k;
      st[k] = b.static_sigma[i];
      dy[k] = b.dynamic_sigma[i];
      st_s[k] = st[k] / scale[k];
      dy_s[k] = dy[k] / scale[k];
      show[static_cast<std::size_t>(k)] = shown(m, priors[r].estimate, k, truth[i]);
    }
    radars.push_back({{"id", sites[r].id},
                      {"crlb_sigma", polarUnits(m, st, show)},
                      {"crlb_dynamic_sigma", polarUnits(m, dy, show)},
                      {"crlb_over_sigma", ratios(m, st_s, show)},
                      {"crlb_dynamic_over_sigma", ratios(m, dy_s, show)}});
  }
  j["radars"] = radars;
  return j;
}

ordered_json truthJson(const sim::Scenario& sc) {
  ordered_json radars = ordered_json::array();
  const std::vector<RadarSite> sites = sc.sites();
  const std::vector<RadarPrior> priors = sc.priors();
  const VecX truth = sc.trueBias();
  for (std::size_t r = 0; r < sites.size(); ++r) {
    std::array<double, kBiasDim> bias{};
    BiasMask show{};
    for (int k = 0; k < kBiasDim; ++k) {
      const int i = kBiasDim * static_cast<int>(r) + k;
      bias[static_cast<std::size_t>(k)] = truth[i];
      show[static_cast<std::size_t>(k)] = shown(sites[r].measures, priors[r].estimate, k, truth[i]);
    }
    radars.push_back({{"id", sites[r].id}, {"bias", polarUnits(sites[r].measures, bias, show)}});
  }
  return {{"scenario", sc.name}, {"radars", radars}};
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

// What was run: the scenario, what was estimated and how, and how the table reads.
void runIntroText(const sim::Scenario& sc, const sim::MonteCarloSummary& s, std::ostream& os) {
  os << "Scenario " << s.scenario << ": " << sc.radars.size() << " radars, " << sc.targets.size()
     << " targets, " << sc.numScans() << " scans of " << sc.period_s << " s.\n";
  bool heights = false, gains = false, offsets = false, flight_levels = false;
  for (const sim::RadarSpec& r : sc.radars) {
    heights = heights || r.measures == Measures::kRangeAzimuthHeight;
    flight_levels = flight_levels || r.flight_level;
    gains = gains || r.estimated(kRangeGain);
    offsets = offsets || r.estimated(kTimeOffset);
  }
  const char* extra = gains && offsets ? " (and range gains and time offsets where listed)"
                      : gains          ? " (and range gains where listed)"
                      : offsets        ? " (and time offsets where listed)"
                                       : "";
  os << "Estimated the range, azimuth and " << (heights ? "elevation or height" : "elevation")
     << " biases" << extra << " of every radar"
     << (flight_levels && !sc.atmosphere_known ? ", and the atmosphere of the 2-D radars," : "")
     << " from the targets they share\n(" << methodText(s) << "), over " << s.runs
     << " Monte Carlo runs with seed " << s.seed << ".\n\n";
  os << "How good: RMS error of the final estimate over the runs, in units of the radar's noise\n"
        "sigma, beside the Cramer-Rao bound (the smallest error any unbiased estimator can reach\n"
        "from the same reports; 'dynamic' if the targets' motion is also used, which\n"
        "--estimator dynamic reaches).\n";
}

// One radar's row per shown component: truth, mean estimate, RMS error against the bounds.
void radarTableText(const sim::RadarStats& r, bool reference, std::ostream& os) {
  os << "\n  " << std::left << std::setw(18) << r.id << std::right << std::setw(10) << "true"
     << std::setw(11) << "estimate" << std::setw(11) << "RMS error" << std::setw(9) << "bound"
     << std::setw(10) << "dynamic" << std::setw(10) << "applied\n";
  for (int k = 0; k < kBiasDim; ++k) {
    const sim::ComponentStats& c = r.components[k];
    if (!shown(r.measures, r.estimated, k, c.truth)) continue;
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
       << fmt(c.truth * f, prec) << std::setw(11) << fmt(c.mean_estimate * f, prec) << std::setw(11)
       << fmt(c.rms_over_sigma, 2) << std::setw(9) << fmt(c.crlb_over_sigma, 2) << std::setw(10)
       << fmt(c.crlb_dynamic_over_sigma, 2);
    // The atmosphere is reported, never applied (docs/model.md sec. 22).
    if (r.measures == Measures::kAtmosphere)
      os << std::setw(10) << "-\n";
    else
      os << std::setw(8) << fmt(100.0 * c.applied_fraction, 0) << "%\n";
  }
  if (r.measures == Measures::kAtmosphere) return;  // no reports of its own
  os << "    position error of its reports against truth: " << fmt(r.position_rms_raw_m, 1)
     << " m raw, " << fmt(r.position_rms_compensated_m, 1) << " m after compensation\n";
}

// The consistency over the runs: NEES, the groups of radars, the motion model and the network
// checks.
void consistencyText(const sim::MonteCarloSummary& s, std::ostream& os) {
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
}

void associationText(const sim::MonteCarloSummary& s, std::ostream& os) {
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

// Warnings, observability, the overall status and the reports.
void statusText(const sim::MonteCarloSummary& s, std::ostream& os) {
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
}

}  // namespace

std::string runText(const sim::Scenario& sc, const sim::MonteCarloSummary& s) {
  std::ostringstream os;
  runIntroText(sc, s, os);
  for (std::size_t ri = 0; ri < s.radars.size(); ++ri)
    radarTableText(s.radars[ri], ri < sc.radars.size() && sc.radars[ri].reference, os);
  os << "('applied': share of runs in which the estimate was precise and significant enough to\n"
        "be removed from the reports; an estimate that could make them worse is not applied.)\n";
  consistencyText(s, os);
  if (s.association.enabled) associationText(s, os);
  statusText(s, os);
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
  const std::vector<RadarSite> sites = sc.sites();
  const std::vector<RadarPrior> priors = sc.priors();
  const VecX truth = sc.trueBias();
  for (std::size_t r = 0; r < sites.size(); ++r) {
    os << "  " << sites[r].id << "\n";
    const BiasVec scale = biasScale(sites[r]);
    const Measures m = sites[r].measures;
    for (int k = 0; k < kBiasDim; ++k) {
      const int i = kBiasDim * static_cast<int>(r) + k;
      if (!shown(m, priors[r].estimate, k, truth[i])) continue;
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

}  // namespace radreg::report
