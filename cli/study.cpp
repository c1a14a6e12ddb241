#include "study.hpp"

#include "common.hpp"

namespace radreg::cli {

void addStudyOptions(CLI::App* cmd, StudyArgs& a) {
  cmd->add_option("--runs", a.runs, "Monte Carlo runs")->capture_default_str();
  a.seed = cmd->add_option("--seed", a.seed_text,
                           "Seed of the study, 0 .. 2^64-1 (default: the scenario's)");
  cmd->add_option("--threads", a.threads, "Worker threads (0: all cores, 1: serial)")
      ->capture_default_str();
  cmd->add_option("--jacobian", a.jacobian,
                  "Where Jacobians are evaluated: fused (bias-corrected fused position, "
                  "re-linearised) or measured (the seed's literal recipe)")
      ->check(CLI::IsMember({"fused", "measured"}))
      ->capture_default_str();
  cmd->add_option("--fusion", a.fusion,
                  "How shared observations are fused: auto (pairwise for two radars, else graph), "
                  "pairwise, exact (reference), graph (production), naive (all pairs as "
                  "independent, over-confident)")
      ->check(CLI::IsMember({"auto", "pairwise", "exact", "graph", "naive"}))
      ->capture_default_str();
  cmd->add_option("--estimator", a.estimator,
                  "pseudo (the seed's pseudo-measurements), dynamic (per-target information "
                  "filters with the constant-velocity motion model; with estimated association "
                  "it takes the radars' plots labelled by the front end), "
                  "askf (augmented-state Kalman filter over all targets: the classical reference)")
      ->check(CLI::IsMember({"pseudo", "dynamic", "askf"}))
      ->capture_default_str();
  a.process_noise_opt =
      cmd->add_option("--process-noise", a.process_noise,
                      "dynamic/askf: assumed horizontal white acceleration std, m/s^2, for every "
                      "target (default: each target's true motion in the scenario)");
  a.process_noise_scale_opt =
      cmd->add_option("--process-noise-scale", a.process_noise_scale,
                      "dynamic/askf: multiplies the scenario-matched process noise (0.1: ten "
                      "times too small)")
          ->capture_default_str();
  cmd->add_option("--association", a.association,
                  "Which reports are the same aircraft: estimated (local trackers and "
                  "track-to-track association), truth (simulator labels), nearest (bias-unaware "
                  "nearest neighbour)")
      ->capture_default_str();
  cmd->add_option("--window-s", a.window_s,
                  "Information older than about this many seconds stops counting (drifting "
                  "biases); 0: all counts")
      ->capture_default_str();
}

sim::MonteCarloOptions studyOptions(const StudyArgs& a, bool time_series) {
  sim::MonteCarloOptions mc;
  mc.runs = a.runs;
  mc.threads = a.threads;
  if (*a.seed) mc.seed = parseSeed(a.seed_text, "--seed");
  mc.estimator = a.jacobian == "fused" ? PairwiseOptions{} : PairwiseOptions::seedLiteral();
  mc.time_series = time_series;
  mc.fusion = sim::parseFusion(a.fusion);
  mc.estimator_kind = sim::parseEstimatorKind(a.estimator);
  if (*a.process_noise_opt) mc.process_noise_mps2 = a.process_noise;
  if (*a.process_noise_scale_opt) mc.process_noise_scale = a.process_noise_scale;
  mc.window_s = a.window_s;
  mc.association.mode = association::associationModeFromString(a.association, "--association");
  try {
    mc.validate();
  } catch (const InputError& e) {
    throw underOption(e, optionName(e.field()));
  }
  return mc;
}

}  // namespace radreg::cli
