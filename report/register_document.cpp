// The CLI's reports of a registration: `register --json` and its text, with the network
// checks, and the map's geometry of the compensated plots.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "detail/units.hpp"
#include "radreg/engine/compensation.hpp"
#include "radreg/report/report.hpp"

namespace radreg::report {

using namespace units;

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

// Radar r's estimate, sigma, applied and observable components (file units; null where not
// observable).
ordered_json registerRadarJson(const std::vector<RadarSite>& sites,
                               const std::vector<RadarPrior>& priors, std::size_t r,
                               const BiasEstimate& e) {
  ordered_json est, sig, applied, observable;
  const BiasMask estimates = estimatesOf(priors, r);
  for (int k = 0; k < kBiasDim; ++k) {
    if (!shown(sites[r].measures, estimates, k)) continue;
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
  return jr;
}

// What became of every report: the pipeline's, the front end's and the estimator's counts.
ordered_json registerIntakeJson(const pipeline::Pipeline& p) {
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
    // Plots stamped at their own times wait for their antenna revolution to end.
    if (c.in_open_revolutions > 0) intake["in_open_revolutions"] = c.in_open_revolutions;
  }
  if (c.north_markers > 0) intake["north_markers"] = c.north_markers;
  if (c.rejected_out_of_order_markers > 0)
    intake["rejected_out_of_order_markers"] = c.rejected_out_of_order_markers;
  intake["estimator"] = intakeJson(p.intake());
  if (c.references_not_used > 0) intake["references_not_used"] = c.references_not_used;
  if (c.rejected_out_of_order_references > 0)
    intake["rejected_out_of_order_references"] = c.rejected_out_of_order_references;
  if (p.options().window_s > 0.0) intake["window_replacements"] = c.window_replacements;
  return intake;
}

}  // namespace

// The estimate's covariance in file units, one block per group of radars whose estimates are
// correlated (a connected component of the network; radars that share no information are
// independent): the observable components it holds, named "<radar>.<key>", and the matrix
// over them, row by row. A range offset and a range gain, or a range bias and the atmosphere,
// are strongly correlated: their sigmas alone misstate what is known of their sum.
ordered_json covarianceJson(const std::vector<RadarSite>& sites,
                            const std::vector<RadarPrior>& priors, const BiasEstimate& e) {
  std::vector<int> index;  // the observable, estimated components
  for (std::size_t r = 0; r < sites.size(); ++r) {
    const BiasMask estimates = estimatesOf(priors, r);
    if (r < priors.size() && priors[r].reference) continue;  // bias-free: no uncertainty
    for (int k = 0; k < kBiasDim; ++k) {
      const int i = kBiasDim * static_cast<int>(r) + k;
      if (estimates[static_cast<std::size_t>(k)] &&
          static_cast<std::size_t>(i) < e.observable.size() && e.observable[i])
        index.push_back(i);
    }
  }
  // Radars joined by a non-zero covariance between any of their components.
  std::vector<std::size_t> root(sites.size());
  for (std::size_t r = 0; r < root.size(); ++r) root[r] = r;
  const auto find = [&](std::size_t r) {
    while (root[r] != r) r = root[r] = root[root[r]];
    return r;
  };
  for (const int a : index)
    for (const int b : index)
      if (a < b && e.covariance(a, b) != 0.0)
        root[find(static_cast<std::size_t>(a / kBiasDim))] =
            find(static_cast<std::size_t>(b / kBiasDim));
  ordered_json blocks = ordered_json::array();
  std::vector<bool> done(sites.size(), false);
  for (const int first : index) {
    const std::size_t g = find(static_cast<std::size_t>(first / kBiasDim));
    if (done[g]) continue;
    done[g] = true;
    std::vector<int> members;
    for (const int i : index)
      if (find(static_cast<std::size_t>(i / kBiasDim)) == g) members.push_back(i);
    const auto unit = [&](int i) {
      return componentUnits(sites[static_cast<std::size_t>(i / kBiasDim)].measures, i % kBiasDim)
          .from_engine;
    };
    ordered_json names = ordered_json::array(), rows = ordered_json::array();
    for (const int a : members) {
      const RadarSite& s = sites[static_cast<std::size_t>(a / kBiasDim)];
      names.push_back(s.id + "." + componentUnits(s.measures, a % kBiasDim).key);
      ordered_json row = ordered_json::array();
      for (const int b : members) row.push_back(e.covariance(a, b) * unit(a) * unit(b));
      rows.push_back(std::move(row));
    }
    blocks.push_back({{"components", std::move(names)}, {"matrix", std::move(rows)}});
  }
  return blocks;
}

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
  for (std::size_t r = 0; r < sites.size(); ++r)
    radars.push_back(registerRadarJson(sites, priors, r, e));
  j["radars"] = radars;
  j["covariance"] = covarianceJson(sites, priors, e);
  // The goodness of fit (docs/model.md eqs. 22, 33c): null where it is not known.
  const ResidualFit fit = p.estimator().residualFit();
  if (fit.dof > 0.0) {
    const auto num = [](double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(); };
    j["fit"] = {
        {"chi2", num(fit.chi2)}, {"dof", fit.dof}, {"variance_factor", num(fit.chi2 / fit.dof)}};
  }
  if (diagnostics.enabled) j["network"] = networkJson(sites, diagnostics);
  if (p.options().window_s > 0.0) j["window_s"] = p.options().window_s;
  j["intake"] = registerIntakeJson(p);
  return j;
}

namespace {

// Why the front end rejected track reports, e.g. " (12 near a radar's site, zenith or nadir)".
std::string frontEndRejections(const association::FrontEndCounts& f) {
  std::ostringstream os;
  const char* sep = " (";
  auto part = [&](std::int64_t n, const char* what) {
    if (n <= 0) return;
    os << sep << n << " " << what;
    sep = ", ";
  };
  part(f.rejected_inconsistent, "inconsistent with their partners under the bias estimate");
  part(f.rejected_invalid, "invalid");
  part(f.rejected_geometry, "near a radar's site, zenith or nadir");
  part(f.rejected_unknown_radar, "of an unknown radar");
  part(f.rejected_out_of_order, "out of time order");
  part(f.rejected_duplicate, "duplicate");
  if (f.rejected() > 0) os << ")";
  return os.str();
}

}  // namespace

std::string registerText(const pipeline::Pipeline& p, const BiasEstimate& e,
                         const pipeline::NetworkDiagnostics& diagnostics) {
  std::ostringstream os;
  const auto& sites = p.network().sites;
  const bool atmosphere = atmosphereIndex(sites) >= 0;
  os << "Registered " << sites.size() - (atmosphere ? 1 : 0) << " radars"
     << (atmosphere ? " and the atmosphere" : "") << ": estimator "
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
      if (!shown(sites[r].measures, estimates, k)) continue;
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
         << (m == Measures::kAtmosphere ? "-"  // reported, never applied (model.md sec. 22)
             : obs && e.applied[i]      ? "yes"
                                        : "no")
         << "\n";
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
       << " not aligned, " << f.rejected() << " rejected" << frontEndRejections(f);
    if (!p.frontEnd()->divergences().empty())
      os << "; the joint loop diverged " << p.frontEnd()->divergences().size()
         << " times and restarted from the prior";
  }
  os << ".\nEstimator: " << p.intake().summary() << ".\n";
  return os.str();
}

ordered_json registerGeometryJson(const pipeline::Pipeline& p, const BiasEstimate& e,
                                  const std::vector<Report>& plots) {
  ordered_json radars = ordered_json::array();
  // The flight levels read in the atmosphere the estimate found.
  const auto sites = sitesInEstimatedAtmosphere(p.network().sites, e);
  for (std::size_t r = 0; r < sites.size(); ++r)
    if (sites[r].measures != Measures::kAtmosphere)  // not a radar: nothing to draw
      radars.push_back(
          {{"id", sites[r].id},
           {"position_m", {sites[r].position[0], sites[r].position[1], sites[r].position[2]}},
           {"max_range_m", sites[r].max_range_m},
           {"reference", r < p.network().priors.size() && p.network().priors[r].reference}});
  // Each sampled plot as it came (raw, in the sites' atmosphere) and compensated, and its radar.
  ordered_json points = ordered_json::array(), raw = ordered_json::array(),
               radar = ordered_json::array();
  for (const Report& rep : plots) {
    const auto r = static_cast<std::size_t>(rep.radar);
    const Vec3 q = commonFromPolar(sites[r], p.compensate(rep, e));
    const Vec3 q0 = commonFromPolar(p.network().sites[r], rep.polar);
    if (!q.allFinite() || !q0.allFinite()) continue;
    points.push_back({q[0], q[1]});
    raw.push_back({q0[0], q0[1]});
    radar.push_back(rep.radar);
  }
  return {{"radars", radars}, {"plots_m", points}, {"plots_raw_m", raw}, {"plots_radar", radar}};
}

}  // namespace radreg::report
