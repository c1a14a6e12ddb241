// radreg.register and radreg.Pipeline: the library's registration (pipeline::Registration)
// over reports given as numpy arrays, returning the `radreg register --json` document
// (docs/python.md).
#include <pybind11/stl.h>

#include <fstream>
#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/pipeline/feed.hpp"
#include "radreg/pipeline/registration.hpp"
#include "radreg/pipeline/state_io.hpp"
#include "radreg/pipeline/unit_check.hpp"
#include "radreg/report/report.hpp"

namespace radreg::python {
namespace {

// The keyword arguments of register() and Pipeline(), as `radreg register` takes its options.
struct Settings {
  pipeline::RegistrationSettings registration;
  std::optional<std::string> prior;  ///< A saved state's JSON text (register --prior-from).
};

pipeline::PipelineState stateOf(const std::string& text, const char* field) {
  try {
    return pipeline::stateFromJson(text, field);
  } catch (const InputError& e) {
    throw InputError(field, std::string(field) + ": " + e.what(), InputError::Verbatim{});
  }
}

pipeline::Network networkOf(const pipeline::Sites& sites, const Settings& s) {
  return pipeline::registrationNetwork(sites, s.registration);
}

pipeline::RegistrationOptions optionsOf(const Settings& s) {
  pipeline::RegistrationOptions o = pipeline::registrationOptions(s.registration);
  if (s.prior) o.prior_from = stateOf(*s.prior, "prior");
  return o;
}

// A registration's errors under the names Python gives them.
InputError underArgument(const InputError& e) {
  if (e.field() == "prior_from")
    return InputError("prior", std::string("prior: ") + e.what(), InputError::Verbatim{});
  if (e.field() == "resume")
    return InputError("state", std::string("state: ") + e.what(), InputError::Verbatim{});
  return e;
}

// The register document of the pipeline's estimate now (withheld where the checks say so), with
// the reports' unit warnings, as `radreg register --json` prints it.
std::string document(const pipeline::Pipeline& p, const pipeline::UnitCheck& units) {
  const pipeline::NetworkDiagnostics diag = p.diagnostics();
  const BiasEstimate e = pipeline::Pipeline::withheld(p.estimate(), diag);
  nlohmann::ordered_json doc = report::registerJson(p, e, diag);
  const std::vector<std::string> w = units.warnings();
  if (!w.empty()) doc["warnings"] = w;
  return doc.dump();
}

void observe(pipeline::UnitCheck& units, const pipeline::RadarScan& scan) {
  for (Report r : scan.reports) {
    r.radar = scan.radar;
    units.observe(r);
  }
}

std::string registerReports(const pipeline::Sites& sites, const py::dict& table,
                            const Settings& s) {
  Table t = tableOf(table);
  py::gil_scoped_release release;
  const pipeline::Network net = networkOf(sites, s);
  std::optional<pipeline::Registration> reg;
  try {
    reg.emplace(net, std::make_shared<const AdditivePolarBias>(), optionsOf(s));
  } catch (const InputError& e) {
    throw underArgument(e);
  }
  bool labelled = false;
  std::vector<pipeline::RadarScan> scans =
      pipeline::readReportColumns(t.columns, sites.sites(), &labelled);
  const bool together = pipeline::scansTogether(scans);
  pipeline::UnitCheck units(net.sites);
  pipeline::RecordedFeed feed(std::move(scans), {}, labelled);
  reg->start(labelled, together);
  reg->feed(feed, {}, [&](const pipeline::RadarScan& scan) { observe(units, scan); });
  reg->pipeline().finish();
  return document(reg->pipeline(), units);
}

// An incremental registration (radreg.Pipeline): the reports of each add() go through the
// pipeline as a live feed's do (`register --follow`): the radars are not assumed to scan
// together. Calls from several Python threads take turns.
class IncrementalRegistration {
 public:
  IncrementalRegistration(pipeline::Sites sites, Settings settings, bool labelled,
                          std::optional<std::string> state)
      : sites_(std::move(sites)),
        settings_(std::move(settings)),
        net_(networkOf(sites_, settings_)),
        labelled_(labelled),
        units_(net_.sites) {
    start(std::move(state));
  }
  void add(const py::dict& table) {
    Table t = tableOf(table);
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mu_);
    bool labelled = false;
    std::vector<pipeline::RadarScan> scans =
        pipeline::readReportColumns(t.columns, sites_.sites(), &labelled);
    if (labelled_ && !labelled && !scans.empty())
      throw InputError("target",
                       "reports: target: this pipeline registers labelled reports (labelled=True) "
                       "and the reports have no target column");
    if (!labelled_)  // an unlabelled pipeline associates the reports itself
      for (pipeline::RadarScan& scan : scans) scan.labels.clear();
    pipeline::RecordedFeed feed(std::move(scans), {}, labelled_);
    reg_->feed(feed, {}, [&](const pipeline::RadarScan& scan) { observe(units_, scan); });
  }
  std::string estimate() {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mu_);
    return document(reg_->pipeline(), units_);
  }
  std::string finish() {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mu_);
    reg_->pipeline().finish();
    return document(reg_->pipeline(), units_);
  }
  std::string state() {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mu_);
    return pipeline::stateToJson(reg_->pipeline().state());
  }
  void restore(const std::string& text) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mu_);
    start(text);
  }
  double time() {
    std::lock_guard<std::mutex> lock(mu_);
    return reg_->pipeline().time();
  }

 private:
  // A new registration, resumed from `state` if given.
  void start(std::optional<std::string> state) {
    pipeline::RegistrationOptions o = optionsOf(settings_);
    if (state) o.resume = stateOf(*state, "state");
    try {
      std::optional<pipeline::Registration> reg;
      reg.emplace(net_, std::make_shared<const AdditivePolarBias>(), std::move(o));
      reg->start(labelled_, false);
      reg_ = std::move(reg);
    } catch (const InputError& e) {
      throw underArgument(e);
    }
    units_ = pipeline::UnitCheck(net_.sites);
  }

  pipeline::Sites sites_;
  Settings settings_;
  pipeline::Network net_;
  bool labelled_;
  pipeline::UnitCheck units_;
  std::optional<pipeline::Registration> reg_;
  std::mutex mu_;
};

Settings settingsOf(std::string estimator, std::string association, std::string fusion,
                    double window_s, std::string time_stamps, std::string checks,
                    std::optional<double> process_noise, std::optional<std::string> prior) {
  Settings s;
  pipeline::RegistrationSettings& r = s.registration;
  r.estimator = std::move(estimator);
  r.association = std::move(association);
  r.fusion = std::move(fusion);
  r.window_s = window_s;
  r.time_stamps = std::move(time_stamps);
  r.checks = std::move(checks);
  r.process_noise = process_noise;
  s.prior = std::move(prior);
  return s;
}

}  // namespace

void bindRegistration(py::module_& m) {
  m.def(
      "read_reports",
      [](const std::string& path, const pipeline::Sites& sites) {
        std::vector<pipeline::ReportRow> rows;
        bool labelled = false;
        {
          py::gil_scoped_release release;
          std::ifstream in(path, std::ios::binary);
          if (!in) throw InputError("path", "'" + path + "': cannot open the reports file");
          pipeline::ReportsCsvReader reader(in, path, sites.sites());
          pipeline::ReportRow row;
          while (reader.next(row)) {
            if (static_cast<std::int64_t>(rows.size()) >= pipeline::kMaxCsvRowsInMemory)
              throw InputError("path", path + ": has more than " +
                                           std::to_string(pipeline::kMaxCsvRowsInMemory) +
                                           " rows, the most read at once");
            rows.push_back(row);
          }
          labelled = reader.labelled();
        }
        return arraysOf(rows, sites.sites(), labelled);
      },
      py::arg("path"), py::arg("sites"));
  m.def(
      "register",
      [](const pipeline::Sites& sites, const py::dict& table, std::string estimator,
         std::string association, std::string fusion, double window_s, std::string time_stamps,
         std::string checks, std::optional<double> process_noise,
         std::optional<std::string> prior) {
        return registerReports(
            sites, table,
            settingsOf(std::move(estimator), std::move(association), std::move(fusion), window_s,
                       std::move(time_stamps), std::move(checks), process_noise, std::move(prior)));
      },
      py::arg("sites"), py::arg("table"), py::arg("estimator"), py::arg("association"),
      py::arg("fusion"), py::arg("window_s"), py::arg("time_stamps"), py::arg("checks"),
      py::arg("process_noise"), py::arg("prior"));
  py::class_<IncrementalRegistration>(m, "Pipeline")
      .def(py::init([](const pipeline::Sites& sites, std::string estimator, std::string association,
                       std::string fusion, double window_s, std::string time_stamps,
                       std::string checks, std::optional<double> process_noise,
                       std::optional<std::string> prior, bool labelled,
                       std::optional<std::string> state) {
             return std::make_unique<IncrementalRegistration>(
                 sites,
                 settingsOf(std::move(estimator), std::move(association), std::move(fusion),
                            window_s, std::move(time_stamps), std::move(checks), process_noise,
                            std::move(prior)),
                 labelled, std::move(state));
           }),
           py::arg("sites"), py::arg("estimator"), py::arg("association"), py::arg("fusion"),
           py::arg("window_s"), py::arg("time_stamps"), py::arg("checks"), py::arg("process_noise"),
           py::arg("prior"), py::arg("labelled"), py::arg("state"))
      .def("add", &IncrementalRegistration::add, py::arg("table"))
      .def("estimate", &IncrementalRegistration::estimate)
      .def("finish", &IncrementalRegistration::finish)
      .def("state", &IncrementalRegistration::state)
      .def("restore", &IncrementalRegistration::restore, py::arg("state"))
      .def_property_readonly("time", &IncrementalRegistration::time);
}

}  // namespace radreg::python
