// The compiled part of the Python module radreg: sites, and radreg's errors as Python's
// (docs/python.md). The Python layer (python/radreg/__init__.py) gives the public names.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "radreg/engine/error.hpp"

namespace radreg::python {
namespace {

pipeline::Sites loadSites(const std::string& path) { return pipeline::loadSites(path); }

}  // namespace
}  // namespace radreg::python

PYBIND11_MODULE(_radreg, m) {
  using namespace radreg;
  using namespace radreg::python;
  m.doc() = "radreg's compiled core; use the package radreg.";
  m.attr("__version__") = RADREG_VERSION;
  // Bad input is a ValueError (radreg.InputError, with the field it names); anything else of
  // radreg's a RuntimeError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      if (PyErr_Occurred()) return;  // Python's own error came first: it is the one raised
      py::object cls = py::module_::import("radreg").attr("InputError");
      py::object exc = cls(e.what(), e.field());
      PyErr_SetObject(cls.ptr(), exc.ptr());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  py::class_<pipeline::Sites>(m, "Sites")
      .def_property_readonly("ids",
                             [](const pipeline::Sites& s) {
                               std::vector<std::string> ids;
                               for (const auto& r : s.radars) ids.push_back(r.id);
                               return ids;
                             })
      .def("__len__", [](const pipeline::Sites& s) { return s.radars.size(); });
  m.def("load_sites", &loadSites, py::arg("path"), py::call_guard<py::gil_scoped_release>());
  m.def("parse_sites", &pipeline::parseSites, py::arg("text"), py::arg("source"),
        py::call_guard<py::gil_scoped_release>());
  bindRegistration(m);
  bindSimulation(m);
}
