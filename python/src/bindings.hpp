// The parts of the Python module _radreg (docs/python.md): each binds its functions into the
// module. Private to python/.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "radreg/pipeline/reports_csv.hpp"
#include "radreg/pipeline/sites.hpp"

namespace radreg::python {

namespace py = pybind11;

/// A reports table of numpy arrays as the columns the pipeline reads (readReportColumns),
/// holding every array it points into. Arrays of float64 (a structured array's fields
/// included) are read where they are; other numbers are converted once.
struct Table {
  pipeline::ReportColumns columns;
  std::vector<py::array> arrays;
  std::vector<std::int32_t> radar_codes, target_codes;
  std::vector<std::int64_t> target_numbers;
};

/// The columns of `table`, a mapping of column name to a one-dimensional array (the Python
/// layer turns structured arrays and frames into one). Needs the GIL. Throws InputError naming
/// the column: an unknown name, arrays of unequal length, a column of the wrong kind.
Table tableOf(const py::dict& table);

/// Reports as a dict of numpy arrays: the CSV's columns (time_s, radar, range_m, azimuth_deg,
/// and elevation_deg, height_m or flight_level as the sites need, NaN where a row's radar
/// measures another), and `target` (int64, -1 unknown) when `labels`. Needs the GIL.
py::dict arraysOf(const std::vector<pipeline::RadarScan>& scans,
                  const std::vector<RadarSite>& sites, bool labels);

/// The rows of a reports file as a dict of numpy arrays, in the file's order and with its
/// values (ReportRow::file), as arraysOf(scans) lays them out.
py::dict arraysOf(const std::vector<pipeline::ReportRow>& rows, const std::vector<RadarSite>& sites,
                  bool labels);

void bindRegistration(py::module_& m);
void bindSimulation(py::module_& m);

}  // namespace radreg::python
