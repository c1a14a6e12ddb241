#include "paper.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "output.hpp"
#include "process.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/sim/scenario_io.hpp"

namespace radreg::cli {
namespace {

constexpr int kBaselinesKm[] = {1, 2, 3, 5, 10, 15};
constexpr const char* kCases[] = {"4.2", "4.3"};

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os << std::setprecision(6) << v;
  return os.str();
}

}  // namespace

std::vector<std::string> paperOutputNames() {
  std::vector<std::string> names = {"paper_timeseries.csv", "paper_table.csv"};
  // The figures plot_paper.py draws (its FIGURES table).
  for (const char* f : {"3_4.2_range", "4_4.2_azimuth", "5_4.2_elevation", "6_4.3_azimuth",
                        "7_4.3_range", "8_4.3_elevation"})
    names.push_back("fig" + std::string(f) + ".png");
  return names;
}

std::vector<sim::MonteCarloStudy> paperStudies(const PaperOptions& o) {
  namespace fs = std::filesystem;
  std::vector<sim::MonteCarloStudy> studies;
  for (const char* c : kCases)
    for (int L : kBaselinesKm) {
      const sim::Scenario sc =
          sim::loadScenario((fs::path(o.scenario_dir) /
                             ("paper-" + std::string(c) + "-L" + std::to_string(L) + "km.yaml"))
                                .string());
      // The seed's method (fused, and its literal recipe), and the dynamic estimator.
      for (int m = 0; m < 3; ++m) {
        sim::MonteCarloOptions mc;
        mc.runs = o.runs;
        mc.threads = o.threads;
        mc.estimator = m == 1 ? PairwiseOptions::seedLiteral() : PairwiseOptions{};
        if (m == 2) mc.estimator_kind = sim::EstimatorKind::kDynamic;
        studies.emplace_back(sc, mc);
      }
    }
  return studies;
}

std::string writePaper(const PaperOptions& o, OutputDir& out, const sim::Campaign& campaign,
                       const std::vector<sim::MonteCarloSummary>& summaries) {
  namespace fs = std::filesystem;
  std::ostringstream series, table;
  series << "case,baseline_km,jacobian,component,time_s,rms_over_sigma,uncompensated_over_sigma\n";
  table << "case,baseline_km,component,uncompensated_over_sigma,fused_rms_over_sigma,"
           "measured_rms_over_sigma,dynamic_rms_over_sigma,crlb_over_sigma,"
           "crlb_dynamic_over_sigma,fused_nees,measured_nees,dynamic_nees,nees_lo,nees_hi\n";
  std::ostringstream text;
  text << "Final residual of radar R2's biases, RMS over " << o.runs
       << " runs / noise sigma (seed's 'relative residual systematic error')\n"
       << "case  L(km)  component   fused  measured  static-CRLB   dynamic  dynamic-CRLB   NEES "
          "fused/measured/dynamic\n";
  std::size_t next = 0;
  for (const char* c : kCases) {
    for (int L : kBaselinesKm) {
      const sim::Scenario& sc = campaign.study(static_cast<int>(3 * next)).scenario();
      const sim::MonteCarloSummary* res = &summaries[3 * next++];
      const sim::RadarStats& r2f = res[0].radars[1];
      const sim::RadarStats& r2m = res[1].radars[1];
      const sim::RadarStats& r2d = res[2].radars[1];
      const char* kNames[3] = {"fused", "measured", "dynamic"};
      for (int k = 0; k < kPolarDim; ++k) {  // the seed's scenarios have no range gain
        const double unc = std::abs(r2f.components[k].truth) / sc.radars[1].sigma[k];
        for (int m = 0; m < 3; ++m) {
          const int col = kBiasDim + k;  // radar R2
          for (int s = 0; s < res[m].rms_over_sigma_series.rows(); ++s)
            series << c << "," << L << "," << kNames[m] << "," << biasComponentName(k) << ","
                   << res[m].scan_times_s[s] << "," << num(res[m].rms_over_sigma_series(s, col))
                   << "," << unc << "\n";
        }
        const auto& cf = r2f.components[k];
        table << c << "," << L << "," << biasComponentName(k) << "," << unc << ","
              << num(cf.rms_over_sigma) << "," << num(r2m.components[k].rms_over_sigma) << ","
              << num(r2d.components[k].rms_over_sigma) << "," << num(cf.crlb_over_sigma) << ","
              << num(cf.crlb_dynamic_over_sigma) << "," << num(res[0].nees_mean) << ","
              << num(res[1].nees_mean) << "," << num(res[2].nees_mean) << ","
              << num(res[0].nees_interval95.lo) << "," << num(res[0].nees_interval95.hi) << "\n";
        text << std::left << std::setw(6) << c << std::right << std::setw(5) << L << "  "
             << std::left << std::setw(10) << biasComponentName(k) << std::right << std::fixed
             << std::setprecision(3) << std::setw(7) << cf.rms_over_sigma << std::setw(10)
             << r2m.components[k].rms_over_sigma << std::setw(13) << cf.crlb_over_sigma
             << std::setw(10) << r2d.components[k].rms_over_sigma << std::setw(14)
             << cf.crlb_dynamic_over_sigma << std::setw(10) << std::setprecision(2)
             << res[0].nees_mean << " / " << res[1].nees_mean << " / " << res[2].nees_mean << "\n";
      }
    }
  }
  out.write("paper_timeseries.csv", series.str());
  out.write("paper_table.csv", table.str());
  text << "NEES: 6 degrees of freedom, 95% interval for the mean over " << o.runs << " runs ["
       << std::setprecision(2) << meanNeesInterval(6, o.runs).lo << ", "
       << meanNeesInterval(6, o.runs).hi << "].\n";
  text << "Wrote " << (fs::path(o.out_dir) / "paper_timeseries.csv").string() << " and "
       << (fs::path(o.out_dir) / "paper_table.csv").string() << "\n";
  ProcessResult plot;
  if (o.plots) {
    spdlog::debug("plotting: {} {} {}", o.python, o.plot_script, out.staging().string());
    plot = runProcess({o.python, o.plot_script, out.staging().string()});
    if (plot.ok()) text << "Wrote figures fig3..fig8 (PNG) into " << o.out_dir << "\n";
  }
  out.commit();
  if (o.plots && !plot.ok())
    throw Error("plotting failed (" + plot.describe() + "): " + o.python + " " + o.plot_script +
                "; the CSV files are written; use --no-plots to skip the figures");
  return text.str();
}

void addPaperOptions(CLI::App& cmd, PaperOptions& po, const DataFiles& data) {
  po.scenario_dir = data.scenario_dir;
  po.plot_script = data.paper_plot;
  cmd.add_option("--runs", po.runs, "Monte Carlo runs per scenario")->capture_default_str();
  cmd.add_option("--threads", po.threads, "Worker threads (0: all cores)")->capture_default_str();
  cmd.add_option("--out", po.out_dir, "Output directory")->capture_default_str();
  cmd.add_option("--scenarios", po.scenario_dir, "Directory of the paper scenarios")
      ->capture_default_str();
  po.python_opt = cmd.add_option("--python", po.python, "Python interpreter with matplotlib")
                      ->capture_default_str();
  cmd.add_flag_function(
      "--no-plots", [&po](std::int64_t) { po.plots = false; }, "Write the CSV files only");
}

void runPaper(PaperOptions po, const GlobalArgs& global, int* argc, char*** argv,
              std::unique_ptr<CampaignRunner>& runner) {
  if (*po.python_opt) checkExecutable(po.python, "--python");
  po.quiet = global.quiet;
  runner = std::make_unique<CampaignRunner>(argc, argv);
  std::vector<sim::MonteCarloStudy> studies;
  std::optional<OutputDir> out;
  runner->setUp([&] {
    if (po.runs < 1) throw InputError("--runs", "must be >= 1, got " + std::to_string(po.runs));
    studies = paperStudies(po);
    if (runner->root()) out.emplace(po.out_dir, "--out", paperOutputNames());
  });
  sim::Campaign c(std::move(studies));
  const auto summaries = runner->run(c, po.threads, makeCampaignProgress(global.quiet, "paper"));
  if (!summaries) return;  // another rank reports
  std::cout << writePaper(po, *out, c, *summaries);
}

}  // namespace radreg::cli
