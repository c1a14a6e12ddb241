// radreg: the command-line client of the registration library. Each subcommand lives in its
// own file (cli/<subcommand>.cpp); this one parses the command line, dispatches, and maps the
// error hierarchy to exit statuses (cli/common.hpp).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <stdexcept>

#include "asterix_dump.hpp"
#include "bound.hpp"
#include "campaign.hpp"
#include "common.hpp"
#include "generate.hpp"
#include "output.hpp"
#include "paper.hpp"
#include "register.hpp"
#include "run.hpp"
#include "serve.hpp"
#include "simulate.hpp"

namespace {

using namespace radreg::cli;

struct Commands {
  CLI::App *run, *campaign, *simulate, *reg, *serve, *bound, *paper, *gen, *grid, *sweep, *dump;
  RunArgs run_args;
  CampaignArgs campaign_args;
  SimulateArgs simulate_args;
  RegisterArgs register_args;
  ServeArgs serve_args;
  BoundArgs bound_args;
  PaperOptions paper_args;
  GridArgs grid_args;
  SweepArgs sweep_args;
  AsterixDumpArgs dump_args;
};

void addCommands(CLI::App& app, Commands& c, const GlobalArgs& global) {
  c.run = app.add_subcommand("run", "Monte Carlo registration study of a scenario");
  addRunOptions(*c.run, c.run_args);
  c.campaign = app.add_subcommand(
      "campaign",
      "Monte Carlo studies of many scenarios at once, in one process or over the processes of "
      "an MPI job (mpirun -np P radreg campaign ...); each scenario's report is that of run");
  addCampaignOptions(*c.campaign, c.campaign_args);
  c.simulate = app.add_subcommand(
      "simulate",
      "Write one run of a scenario's radar reports as CSV or ASTERIX (what register reads)");
  addSimulateOptions(*c.simulate, c.simulate_args);
  c.reg = app.add_subcommand("register",
                             "Estimate the radars' biases from a reports file or a live feed");
  addRegisterOptions(*c.reg, c.register_args);
  c.register_args.map_script = global.data.map_plot;
  c.serve = app.add_subcommand(
      "serve",
      "Registration as a service: ASTERIX over UDP in, the estimate out as CAT063 and over HTTP "
      "(a dashboard, JSON, Prometheus metrics), until SIGTERM");
  addServeOptions(*c.serve, c.serve_args);
  c.bound = app.add_subcommand("bound", "Static and dynamic Cramer-Rao bounds of a scenario");
  addBoundOptions(*c.bound, c.bound_args);
  c.paper = app.add_subcommand("paper", "Reproduce the seed paper's sections 4.2 and 4.3");
  addPaperOptions(*c.paper, c.paper_args, global.data);
  c.gen = app.add_subcommand("generate", "Write a synthetic network scenario");
  std::tie(c.grid, c.sweep) = addGenerateCommands(*c.gen, c.grid_args, c.sweep_args);
  c.dump = addAsterixCommands(app, c.dump_args);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "radreg: registration of 3-D radar networks (estimation and removal of range, "
      "azimuth and elevation biases)"};
  app.require_subcommand(1);
  app.fallthrough();  // -q and -v work before or after the subcommand
  GlobalArgs global;
  global.data = dataFiles();
  app.add_flag("-q,--quiet", global.quiet, "No progress display");
  app.add_flag("-v,--verbose", global.verbose, "Debug logging on stderr");
  Commands c;
  addCommands(app, c, global);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }

  installSignalCleanup();
  auto logger = spdlog::stderr_color_mt("radreg");
  spdlog::set_default_logger(logger);
  spdlog::set_level(global.verbose ? spdlog::level::debug : spdlog::level::warn);

  // A campaign's processes: they outlive the try block, so that a failure on one rank can end
  // the others (MPI_Abort) before this process leaves.
  std::unique_ptr<CampaignRunner> runner;
  auto fail = [&](int code) {
    if (runner) runner->abortJob(code);
    return code;
  };
  try {
    if (*c.run) {
      runRun(c.run_args, global);
    } else if (*c.campaign) {
      runCampaign(c.campaign_args, global, &argc, &argv, runner);
    } else if (*c.simulate) {
      runSimulate(c.simulate_args);
    } else if (*c.reg) {
      runRegister(c.register_args);
    } else if (*c.serve) {
      runServe(c.serve_args);
    } else if (*c.bound) {
      runBound(c.bound_args);
    } else if (*c.sweep) {
      runSweep(c.sweep_args);
    } else if (*c.grid) {
      runGrid(c.grid_args);
    } else if (*c.dump) {
      runAsterixDump(c.dump_args);
    } else if (*c.paper) {
      runPaper(c.paper_args, global, &argc, &argv, runner);
    }
    if (!runner || runner->root()) flushStdout();
  } catch (const SetupFailedElsewhere&) {
    return kExitBadInput;
  } catch (const radreg::InputError& e) {
    std::cerr << "radreg: error: " << e.what() << "\n";
    return fail(kExitBadInput);
  } catch (const radreg::OutputError& e) {
    std::cerr << "radreg: error: " << e.what() << "\n";
    return fail(kExitOutput);
  } catch (const std::exception& e) {
    std::cerr << "radreg: internal error: " << e.what() << "\n";
    return fail(kExitInternal);
  }
  return kExitOk;
}
