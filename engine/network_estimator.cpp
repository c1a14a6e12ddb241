#include "radreg/engine/network_estimator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <string_view>
#include <thread>
#include <utility>

#include <Eigen/LU>
#include <Eigen/SparseCore>

#include "radreg/engine/divergence.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/information.hpp"

#include "detail/network_solve.hpp"
#include "radreg/engine/prior.hpp"

namespace radreg {

void NetworkOptions::validate(std::size_t num_radars) const {
  if (max_iterations < 1)
    throw InputError("max_iterations", "must be >= 1, got " + std::to_string(max_iterations));
  if (!(iteration_step > 0.0))
    throw InputError("iteration_step", "must be > 0, got " + std::to_string(iteration_step));
  if (!(relinearize_growth >= 0.0))
    throw InputError("relinearize_growth",
                     "must be >= 0, got " + std::to_string(relinearize_growth));
  if (lookahead < 1)
    throw InputError("lookahead", "must be >= 1, got " + std::to_string(lookahead));
  residuals.validate();
  observability.validate();
  validatePriors(priors, num_radars);
  prior.validate(kBiasDim * static_cast<int>(num_radars));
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
  if (atmosphereIndex(sites_) >= 0 && std::string_view(fusion_->name()) == "naive")
    throw InputError("fusion",
                     "naive pairs cannot estimate the atmosphere of radars that report flight "
                     "levels (the exact or graph fusion can; or give the atmosphere)");
  const int m = static_cast<int>(sites_.size());
  info_ = BlockInformation(m);
  graph_ = RadarPairGraph(sites_.size());
  b_lin_ = VecX::Zero(info_.dim());
  fixed_ = referenceMask(options_.priors, info_.dim());
}

BiasInformation NetworkEstimator::withPriors(const BiasInformation& info) const {
  BiasInformation out = info;
  const BiasInformation p = priorTerm(options_.priors, options_.prior, info.dim());
  out.Y += p.Y;
  out.y += p.y;
  return out;
}

BiasInformation NetworkEstimator::information() const {
  BiasInformation out(static_cast<int>(sites_.size()));
  for (const LocalInformation* li : graph_.ordered()) mergeLocal(*li, out);
  return out;
}

BiasEstimate NetworkEstimator::solveChecked(std::string* reason, ResidualFit* fit) const {
  // The graph's connected components (joined where a prior couples them) are separate
  // problems, solved side by side.
  const BiasInformation info = withPriors(information());
  BiasEstimate e = solveBias(info, sites_, fixed_, coupledGroups(info, graph_.components()),
                             options_.observability, fusion_->parallel());
  if (e.status == SolveStatus::kNoData) return e;
  // eq. 33c, unit by unit in radar-set order (deterministic).
  double chi2 = 0.0;
  std::int64_t dof = 0;
  for (const LocalInformation* li : graph_.ordered()) {
    const ResidualSum r = residualChi2(*li, e.mean);
    chi2 += r.chi2;
    dof += r.dof;
  }
  if (fit) *fit = {chi2, static_cast<double>(dof - e.rank)};
  std::string why = residualTest(e, chi2, static_cast<double>(dof - e.rank), options_.residuals);
  if (reason) *reason = std::move(why);
  return e;
}

BiasEstimate NetworkEstimator::estimate() const { return solveChecked(nullptr); }

ResidualFit NetworkEstimator::residualFit() const {
  ResidualFit fit;
  solveChecked(nullptr, &fit);
  return fit;
}

std::string NetworkEstimator::divergenceReason() const {
  std::string why;
  solveChecked(&why);
  return why;
}

NetworkEstimator::NetworkEstimator(NetworkEstimator&&) noexcept = default;
NetworkEstimator& NetworkEstimator::operator=(NetworkEstimator&&) noexcept = default;
NetworkEstimator::~NetworkEstimator() = default;

void NetworkEstimator::addScan(const Scan& scan) {
  groupTargetScans(scan, sites_, intake_, order_, scan_targets_, fusion_->parallel());
  update(scan_targets_, nullptr);
}

void NetworkEstimator::ensureBlockInformation() {
  if (info_current_) return;
  info_.assign(graph_.ordered(),
               fusion_->parallel());  // each row in radar-set order: deterministic
  info_current_ = true;
}

void NetworkEstimator::update(const TargetScans& target_scans,
                              std::vector<LocalInformation>* evaluated) {
  if (target_scans.empty()) return;
  const Parallel& par = fusion_->parallel();
  const VecX scale = noiseScale(sites_);
  std::vector<LocalInformation> units;
  double units_trace = 0.0;
  for (int iter = 1;; ++iter) {
    if (iter == 1 && evaluated)
      units = std::move(*evaluated);
    else
      units = fusion_->evaluate(sites_, *model_, target_scans, b_lin_, options_.jacobian);
    units_trace = normalizedTrace(units, scale);
    if (!options_.relinearize) break;
    const double trace = trace_ + units_trace;
    if (iter == 1 && trace_at_solve_ > 0.0 &&
        trace <= (1.0 + options_.relinearize_growth) * trace_at_solve_)
      break;
    trace_at_solve_ = trace;
    // Iterated update: re-linearise this scan at the estimate that includes it (docs/model.md sec.
    // 4, "nonlinearity").
    ensureBlockInformation();
    info_.add(units, 1.0, par);  // each row in unit order: deterministic
    VecX b_new;
    const bool solved = linearizationSolve(b_new);
    if (!solved) break;
    const double step = (b_new - b_lin_).cwiseQuotient(scale).cwiseAbs().maxCoeff();
    b_lin_ = b_new;
    if (step <= options_.iteration_step || iter >= options_.max_iterations) break;
    info_.add(units, -1.0, par);  // info_ the sum of the units again, for the next iteration
  }
  last_trace_ = units_trace;
  trace_ += last_trace_;
  info_current_ =
      false;  // the graph's units change below (and info_ may still hold this scan's units)
  accumulateUnits(units);
  if (evaluated) *evaluated = std::move(units);  // spent: the caller frees them
}

NetworkEstimator::State NetworkEstimator::state() const {
  State s;
  for (const LocalInformation* li : graph_.ordered()) s.units.push_back(*li);
  s.linearization_point = b_lin_;
  s.trace = trace_;
  s.last_trace = last_trace_;
  s.trace_at_solve = trace_at_solve_;
  s.intake = intake_;
  s.batch = batch_;
  return s;
}

void NetworkEstimator::restore(const State& state) {
  const int m = static_cast<int>(sites_.size());
  checkVector("linearization_point", state.linearization_point, kBiasDim * m);
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  const VecX scale = noiseScale(sites_);
  for (std::size_t u = 0; u < state.units.size(); ++u) {
    const LocalInformation& li = state.units[u];
    checkLocalInformation("units[" + std::to_string(u) + "]", li, m, scale);
    if (!units.emplace(li.radars, li).second)
      throw InputError("units[" + std::to_string(u) + "].radars", "a radar set given twice");
  }
  for (const double t : {state.trace, state.last_trace, state.trace_at_solve})
    if (!(std::isfinite(t) && t >= 0.0))
      throw InputError("trace", "must be finite and >= 0, got " + std::to_string(t));
  state.intake.validate("intake");
  graph_ = RadarPairGraph(sites_.size());
  for (auto& [radars, li] : units) graph_.attach(std::move(li));
  info_ = BlockInformation(m);
  info_current_ = false;
  ensureBlockInformation();
  b_lin_ = state.linearization_point;
  trace_ = state.trace;
  last_trace_ = state.last_trace;
  trace_at_solve_ = state.trace_at_solve;
  intake_ = state.intake;
  batch_ = state.batch;
  solve_.reset();
}

void NetworkEstimator::accumulateUnits(std::vector<LocalInformation>& units) {
  // Lookups in parallel (the index is only read), insertions of new radar sets serially, then
  // each unit's sum in parallel: every total is written by one task.
  const Parallel& par = fusion_->parallel();
  std::vector<LocalInformation*> slot(units.size(), nullptr);
  par.forRange(units.size(), 64, [&](std::size_t begin, std::size_t end) {
    for (std::size_t u = begin; u < end; ++u) {
      const UnitIndex at = graph_.find(units[u].radars);
      if (at >= 0) slot[u] = &graph_.unit(at);
    }
  });
  for (std::size_t u = 0; u < units.size(); ++u)
    if (!slot[u]) graph_.attach(std::move(units[u]));
  par.forRange(units.size(), 64, [&](std::size_t begin, std::size_t end) {
    for (std::size_t u = begin; u < end; ++u) {
      if (!slot[u]) continue;
      slot[u]->Y += units[u].Y;
      slot[u]->y += units[u].y;
      slot[u]->measurements += units[u].measurements;
      slot[u]->cost += units[u].cost;
      slot[u]->residual_dof += units[u].residual_dof;
    }
  });
}

}  // namespace radreg
