// `radreg paper`: the seed's sections 4.2 and 4.3 over all baselines, with CSV, figures and a
// table of final residuals beside the bounds.
#pragma once

#include <string>
#include <vector>

#include "radreg/sim/monte_carlo.hpp"

namespace radreg::cli {

struct PaperOptions {
  int runs = 100;
  int threads = 0;
  std::string scenario_dir;  ///< Holds paper-4.{2,3}-L{1,2,3,5,10,15}km.yaml.
  std::string out_dir = "paper-out";
  std::string python = "/usr/bin/python3";  ///< An interpreter with matplotlib.
  std::string plot_script;
  bool plots = true;
  bool quiet = false;
};

/// Every file `runPaper` may write into its output folder.
std::vector<std::string> paperOutputNames();

/// Runs the study and writes its files; returns the table as plain text.
std::string runPaper(const PaperOptions& options, const sim::ProgressFn& progress);

}  // namespace radreg::cli
