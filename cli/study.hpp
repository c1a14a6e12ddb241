// The options of a Monte Carlo study, shared by `radreg run` and `radreg campaign`.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "radreg/sim/monte_carlo.hpp"

namespace radreg::cli {

struct StudyArgs {
  int runs = 100, threads = 0;
  std::string seed_text, jacobian = "fused", fusion = "auto", estimator = "pseudo",
                         association = "estimated";
  double process_noise = 0.0, process_noise_scale = 1.0, window_s = 0.0;
  CLI::Option *seed = nullptr, *process_noise_opt = nullptr, *process_noise_scale_opt = nullptr;
};

/// Adds --runs, --seed, --threads, --jacobian, --fusion, --estimator, --process-noise,
/// --process-noise-scale, --association and --window-s to `cmd`.
void addStudyOptions(CLI::App* cmd, StudyArgs& a);
/// The study's options as typed, validated; InputError under the option the user typed.
sim::MonteCarloOptions studyOptions(const StudyArgs& a, bool time_series);

}  // namespace radreg::cli
