#include "paper.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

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

std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

std::string runPaper(const PaperOptions& o, const sim::ProgressFn& progress) {
  namespace fs = std::filesystem;
  fs::create_directories(o.out_dir);
  std::ofstream series(fs::path(o.out_dir) / "paper_timeseries.csv");
  std::ofstream table(fs::path(o.out_dir) / "paper_table.csv");
  if (!series || !table) throw InputError("--out", "cannot write into '" + o.out_dir + "'");
  series << "case,baseline_km,jacobian,component,time_s,rms_over_sigma,uncompensated_over_sigma\n";
  table << "case,baseline_km,component,uncompensated_over_sigma,fused_rms_over_sigma,"
           "measured_rms_over_sigma,dynamic_rms_over_sigma,crlb_over_sigma,"
           "crlb_dynamic_over_sigma,fused_nees,measured_nees,dynamic_nees,nees_lo,nees_hi\n";
  std::ostringstream text;
  text << "Final residual of radar R2's biases, RMS over " << o.runs
       << " runs / noise sigma (seed's 'relative residual systematic error')\n"
       << "case  L(km)  component   fused  measured  static-CRLB   dynamic  dynamic-CRLB   NEES "
          "fused/measured/dynamic\n";
  for (const char* c : kCases) {
    for (int L : kBaselinesKm) {
      const std::string file = (fs::path(o.scenario_dir) /
                                ("paper-" + std::string(c) + "-L" + std::to_string(L) + "km.yaml"))
                                   .string();
      const sim::Scenario sc = sim::loadScenario(file);
      // The seed's method (fused, and its literal recipe), and the dynamic estimator.
      sim::MonteCarloSummary res[3];
      for (int m = 0; m < 3; ++m) {
        sim::MonteCarloOptions mc;
        mc.runs = o.runs;
        mc.threads = o.threads;
        mc.estimator = m == 1 ? PairwiseOptions::seedLiteral() : PairwiseOptions{};
        if (m == 2) mc.estimator_kind = sim::EstimatorKind::kDynamic;
        res[m] = sim::runMonteCarlo(sc, mc, progress);
        spdlog::debug("{}", res[m].briefReport());
      }
      const sim::RadarStats& r2f = res[0].radars[1];
      const sim::RadarStats& r2m = res[1].radars[1];
      const sim::RadarStats& r2d = res[2].radars[1];
      const char* kNames[3] = {"fused", "measured", "dynamic"};
      for (int k = 0; k < kBiasDim; ++k) {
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
  series.close();
  table.close();
  text << "NEES: 6 degrees of freedom, 95% interval for the mean over " << o.runs << " runs ["
       << std::setprecision(2) << meanNeesInterval(6, o.runs).lo << ", "
       << meanNeesInterval(6, o.runs).hi << "].\n";
  text << "Wrote " << (fs::path(o.out_dir) / "paper_timeseries.csv").string() << " and "
       << (fs::path(o.out_dir) / "paper_table.csv").string() << "\n";
  if (o.plots) {
    const std::string cmd =
        quoted(o.python) + " " + quoted(o.plot_script) + " " + quoted(o.out_dir);
    spdlog::debug("plotting: {}", cmd);
    const int rc = std::system(cmd.c_str());
    if (rc != 0)
      throw Error("plotting failed (exit " + std::to_string(rc) + "): " + cmd +
                  "; the CSV files are written; use --no-plots to skip the figures");
    text << "Wrote figures fig3..fig8 (PNG) into " << o.out_dir << "\n";
  }
  return text.str();
}

}  // namespace radreg::cli
