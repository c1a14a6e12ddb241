// radreg.simulate, radreg.run and radreg.bound: the simulator's reports as numpy arrays, and
// the `radreg run --json` / `radreg bound --json` documents (docs/python.md).
#include <pybind11/stl.h>

#include <cstdint>

#include "bindings.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/report/report.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_io.hpp"

namespace radreg::python {
namespace {

// A seed as a Python int, 0 .. 2^64-1 (None: the scenario's).
std::optional<std::uint64_t> seedOf(const std::optional<py::int_>& seed) {
  if (!seed) return std::nullopt;
  const py::int_ lo(0), hi(py::int_(py::reinterpret_steal<py::object>(
                            PyLong_FromUnsignedLongLong(~std::uint64_t{0}))));
  if (*seed < lo || *seed > hi)
    throw InputError("seed",
                     "must be in 0 .. 2^64-1, got " +
                         py::str(static_cast<const py::handle&>(*seed)).cast<std::string>());
  return PyLong_AsUnsignedLongLong(seed->ptr());
}

struct RunSettings {
  int runs = 100, threads = 0;
  std::optional<py::int_> seed;
  std::string jacobian = "fused", fusion = "auto", estimator = "pseudo", association = "estimated";
  std::optional<double> process_noise;
  double process_noise_scale = 1.0, window_s = 0.0;
};

// As `radreg run` reads its options (cli/study.cpp).
sim::MonteCarloOptions monteCarloOptions(const RunSettings& a) {
  sim::MonteCarloOptions mc;
  mc.runs = a.runs;
  mc.threads = a.threads;
  mc.seed = seedOf(a.seed);
  if (a.jacobian != "fused" && a.jacobian != "measured")
    throw InputError("jacobian", "must be fused or measured, got '" + a.jacobian + "'");
  mc.estimator = a.jacobian == "fused" ? PairwiseOptions{} : PairwiseOptions::seedLiteral();
  mc.time_series = false;
  mc.fusion = sim::parseFusion(a.fusion);
  mc.estimator_kind = sim::parseEstimatorKind(a.estimator);
  if (a.process_noise) mc.process_noise_mps2 = *a.process_noise;
  mc.process_noise_scale = a.process_noise_scale;
  mc.window_s = a.window_s;
  mc.association.mode = association::associationModeFromString(a.association, "association");
  mc.validate();
  return mc;
}

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<sim::Scenario>(m, "Scenario")
      .def_readonly("name", &sim::Scenario::name)
      .def_property_readonly("radar_ids", [](const sim::Scenario& sc) {
        std::vector<std::string> ids;
        for (const auto& r : sc.radars) ids.push_back(r.id);
        return ids;
      });
  m.def("load_scenario", &sim::loadScenario, py::arg("path"),
        py::call_guard<py::gil_scoped_release>());
  m.def("parse_scenario", &sim::parseScenario, py::arg("text"), py::arg("source"),
        py::call_guard<py::gil_scoped_release>());
  m.def(
      "simulate",
      [](const sim::Scenario& sc, std::optional<py::int_> seed, bool labels) {
        const std::uint64_t run_seed = sim::runSeed(seedOf(seed).value_or(sc.seed), 0);
        std::vector<pipeline::RadarScan> scans;
        {
          py::gil_scoped_release release;
          scans = sim::simulatedReports(sc, AdditivePolarBias{}, run_seed, labels);
        }
        // The truth labels always (the Python layer keeps them apart without `labels`).
        return py::make_tuple(arraysOf(scans, sc.sites(), true), report::truthJson(sc).dump());
      },
      py::arg("scenario"), py::arg("seed"), py::arg("labels"));
  m.def(
      "run",
      [](const sim::Scenario& sc, int runs, std::optional<py::int_> seed, int threads,
         std::string jacobian, std::string fusion, std::string estimator, std::string association,
         std::optional<double> process_noise, double process_noise_scale, double window_s) {
        RunSettings a;
        a.runs = runs;
        a.seed = std::move(seed);
        a.threads = threads;
        a.jacobian = std::move(jacobian);
        a.fusion = std::move(fusion);
        a.estimator = std::move(estimator);
        a.association = std::move(association);
        a.process_noise = process_noise;
        a.process_noise_scale = process_noise_scale;
        a.window_s = window_s;
        const sim::MonteCarloOptions mc = monteCarloOptions(a);
        py::gil_scoped_release release;
        return report::runJson(sim::runMonteCarlo(sc, mc)).dump();
      },
      py::arg("scenario"), py::arg("runs"), py::arg("seed"), py::arg("threads"),
      py::arg("jacobian"), py::arg("fusion"), py::arg("estimator"), py::arg("association"),
      py::arg("process_noise"), py::arg("process_noise_scale"), py::arg("window_s"));
  m.def(
      "bound",
      [](const sim::Scenario& sc) {
        return report::boundJson(sc, sim::computeBounds(sc, AdditivePolarBias{})).dump();
      },
      py::arg("scenario"), py::call_guard<py::gil_scoped_release>());
}

}  // namespace radreg::python
