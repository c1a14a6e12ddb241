// numpy arrays to the pipeline's reports table and back (docs/python.md, "Reports").
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>
#include <unordered_map>

#include "bindings.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::python {
namespace {

[[noreturn]] void bad(const std::string& column, const std::string& what) {
  throw InputError(column, "reports: " + column + ": " + what, InputError::Verbatim{});
}

py::array oneDimensional(py::handle obj, const std::string& name, std::size_t& size) {
  py::array a = py::array::ensure(obj);
  if (!a) bad(name, "is not an array");
  if (a.ndim() != 1)
    bad(name, "must be one-dimensional, got " + std::to_string(a.ndim()) + " dimensions");
  const auto n = static_cast<std::size_t>(a.shape(0));
  if (size == std::numeric_limits<std::size_t>::max()) size = n;
  if (n != size)
    bad(name,
        "has " + std::to_string(n) + " values, the columns before it " + std::to_string(size));
  return a;
}

// A float64 column read where it is (strided); other numbers converted to float64 once.
pipeline::ReportColumns::Column<double> doubles(Table& t, py::handle obj, const std::string& name,
                                                std::size_t& size) {
  py::array a = oneDimensional(obj, name, size);
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    bad(name, "must be numbers, got an array of " + std::string(py::str(a.dtype())));
  if (!py::isinstance<py::array_t<double>>(a) || a.strides(0) % py::ssize_t(sizeof(double)) != 0)
    a = a.attr("astype")("float64");
  t.arrays.push_back(a);
  return {static_cast<const double*>(a.data()), a.strides(0) / py::ssize_t(sizeof(double))};
}

// Appends code point `c` as UTF-8; false for a surrogate or past U+10FFFF (numpy's UCS-4 may
// hold any 32-bit value when a buffer is viewed as text).
bool appendUtf8(std::string& out, std::uint32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xc0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3f));
  } else if (c < 0x10000) {
    if (c >= 0xd800 && c <= 0xdfff) return false;
    out += static_cast<char>(0xe0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (c & 0x3f));
  } else if (c <= 0x10ffff) {
    out += static_cast<char>(0xf0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3f));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (c & 0x3f));
  } else {
    return false;
  }
  return true;
}

// The texts of a column of strings ('U', 'S' or objects) as codes into its distinct texts;
// None and an empty text are code -1 when `none_code`.
void textCodes(py::array a, const std::string& name, std::vector<std::int32_t>& codes,
               std::vector<std::string>& texts, bool none_code) {
  const char kind = a.dtype().kind();
  const auto n = static_cast<std::size_t>(a.shape(0));
  codes.resize(n);
  std::unordered_map<std::string, std::int32_t> index;
  std::string text;
  auto code = [&](std::size_t i) {
    if (none_code && text.empty()) {
      codes[i] = -1;
      return;
    }
    auto [it, fresh] = index.try_emplace(text, static_cast<std::int32_t>(texts.size()));
    if (fresh) texts.push_back(text);
    codes[i] = it->second;
  };
  const auto* base = static_cast<const char*>(a.data());
  const py::ssize_t stride = a.strides(0), width = a.itemsize();
  if (kind == 'U') {  // UCS-4, padded with zeros; written out as UTF-8
    for (std::size_t i = 0; i < n; ++i) {
      text.clear();
      const char* item = base + static_cast<py::ssize_t>(i) * stride;
      for (py::ssize_t k = 0; k + 4 <= width; k += 4) {
        std::uint32_t c = 0;
        std::memcpy(&c, item + k, 4);
        if (c == 0) break;
        if (!appendUtf8(text, c))
          bad(name, "holds an invalid character (code point " + std::to_string(c) +
                        ") at reports[" + std::to_string(i) + "]");
      }
      code(i);
    }
  } else if (kind == 'S') {
    for (std::size_t i = 0; i < n; ++i) {
      const char* item = base + static_cast<py::ssize_t>(i) * stride;
      text.assign(item, strnlen(item, static_cast<std::size_t>(width)));
      code(i);
    }
  } else if (kind == 'O') {
    for (std::size_t i = 0; i < n; ++i) {
      PyObject* item = nullptr;
      std::memcpy(&item, base + static_cast<py::ssize_t>(i) * stride, sizeof item);
      py::handle v(item);
      if (v.is_none() && none_code) {
        text.clear();
      } else if (py::isinstance<py::str>(v)) {
        text = v.cast<std::string>();
      } else if (none_code && PyLong_Check(v.ptr()) && !PyBool_Check(v.ptr())) {
        text = py::str(v).cast<std::string>();  // a whole number's text, as in a file
      } else {
        bad(name, "must be strings, got " + std::string(py::repr(v)) + " at reports[" +
                      std::to_string(i) + "]");
      }
      code(i);
    }
  } else {
    bad(name, "must be strings, got an array of " + std::string(py::str(a.dtype())));
  }
}

void radarColumn(Table& t, py::handle obj, std::size_t& size) {
  py::array a = oneDimensional(obj, "radar", size);
  if (a.dtype().kind() != 'U' && a.dtype().kind() != 'S' && a.dtype().kind() != 'O')
    bad("radar",
        "must be the radars' ids (strings), got an array of " + std::string(py::str(a.dtype())));
  textCodes(a, "radar", t.radar_codes, t.columns.radar_ids, false);
  t.columns.radar = {t.radar_codes.data(), 1};
}

// Integers are label numbers (-1 unknown); whole floats too, NaN unknown; strings are read as a
// CSV's target cells.
void targetColumn(Table& t, py::handle obj, std::size_t& size) {
  py::array a = oneDimensional(obj, "target", size);
  const char kind = a.dtype().kind();
  if (kind == 'i' || kind == 'u') {
    if (!py::isinstance<py::array_t<std::int64_t>>(a) || a.strides(0) % 8 != 0)
      a = a.attr("astype")("int64");
    t.arrays.push_back(a);
    t.columns.target_numbers = {static_cast<const std::int64_t*>(a.data()), a.strides(0) / 8};
  } else if (kind == 'f') {
    py::array_t<double> f = a.attr("astype")("float64");
    const auto v = f.unchecked<1>();
    t.target_numbers.resize(static_cast<std::size_t>(v.shape(0)));
    for (py::ssize_t i = 0; i < v.shape(0); ++i) {
      const double x = v(i);
      if (std::isnan(x)) {
        t.target_numbers[static_cast<std::size_t>(i)] = -1;
      } else if (x >= 0.0 && x < 9007199254740992.0 && x == std::floor(x)) {
        t.target_numbers[static_cast<std::size_t>(i)] = static_cast<std::int64_t>(x);
      } else {
        throw InputError("target",
                         "reports[" + std::to_string(i) +
                             "]: target: must be a whole number >= 0 or NaN (unknown), got " +
                             std::string(py::repr(py::float_(x))),
                         InputError::Verbatim{});
      }
    }
    t.columns.target_numbers = {t.target_numbers.data(), 1};
  } else {
    textCodes(a, "target", t.target_codes, t.columns.target_texts, true);
    t.columns.target_codes = {t.target_codes.data(), 1};
  }
}

}  // namespace

Table tableOf(const py::dict& table) {
  Table t;
  std::size_t size = std::numeric_limits<std::size_t>::max();
  pipeline::ReportColumns& c = t.columns;
  for (auto [key, value] : table) {
    if (!py::isinstance<py::str>(key)) bad(std::string(py::repr(key)), "column names are strings");
    const std::string name = key.cast<std::string>();
    if (name == "time_s")
      c.time_s = doubles(t, value, name, size);
    else if (name == "range_m")
      c.range_m = doubles(t, value, name, size);
    else if (name == "azimuth_deg")
      c.azimuth_deg = doubles(t, value, name, size);
    else if (name == "elevation_deg")
      c.elevation_deg = doubles(t, value, name, size);
    else if (name == "height_m")
      c.height_m = doubles(t, value, name, size);
    else if (name == "flight_level")
      c.flight_level = doubles(t, value, name, size);
    else if (name == "radar")
      radarColumn(t, value, size);
    else if (name == "target")
      targetColumn(t, value, size);
    else
      bad(name,
          "unknown column (the columns are time_s, radar, range_m, azimuth_deg, elevation_deg, "
          "height_m or flight_level (one or more), and an optional target)");
  }
  c.size = size == std::numeric_limits<std::size_t>::max() ? 0 : size;
  return t;
}

namespace {

// The arrays of a reports table, filled row by row.
class ArraysBuilder {
 public:
  ArraysBuilder(const std::vector<RadarSite>& sites, std::size_t n, bool labels)
      : sites_(sites), labels_(labels) {
    for (const RadarSite& s : sites) {
      if (s.measures == Measures::kAtmosphere) continue;
      width_ = std::max(width_, s.id.size());
      (s.flight_level                                ? has_fl_
       : s.measures == Measures::kRangeAzimuthHeight ? has_h_
                                                     : has_el_) = true;
    }
    const auto count = static_cast<py::ssize_t>(n);
    time_ = py::array_t<double>(count);
    range_ = py::array_t<double>(count);
    az_ = py::array_t<double>(count);
    el_ = py::array_t<double>(has_el_ ? count : 0);
    h_ = py::array_t<double>(has_h_ ? count : 0);
    fl_ = py::array_t<double>(has_fl_ ? count : 0);
    target_ = py::array_t<std::int64_t>(labels ? count : 0);
    radar_ = py::array(py::dtype("S" + std::to_string(width_)), std::vector<py::ssize_t>{count});
    std::memset(radar_.mutable_data(), 0, n * width_);
  }
  // One row: range m, azimuth deg, the radar's third value in the file's unit.
  void add(double time_s, RadarIndex radar, const Vec3& file, std::uint64_t label) {
    const RadarSite& site = sites_[static_cast<std::size_t>(radar)];
    const double nan = std::numeric_limits<double>::quiet_NaN();
    time_.mutable_data()[i_] = time_s;
    range_.mutable_data()[i_] = file[0];
    az_.mutable_data()[i_] = file[1];
    if (has_el_) el_.mutable_data()[i_] = nan;
    if (has_h_) h_.mutable_data()[i_] = nan;
    if (has_fl_) fl_.mutable_data()[i_] = nan;
    py::array_t<double>& third = site.flight_level                                ? fl_
                                 : site.measures == Measures::kRangeAzimuthHeight ? h_
                                                                                  : el_;
    third.mutable_data()[i_] = file[2];
    std::memcpy(static_cast<char*>(radar_.mutable_data()) + i_ * width_, site.id.data(),
                site.id.size());
    if (labels_) target_.mutable_data()[i_] = static_cast<std::int64_t>(label);
    ++i_;
  }
  py::dict arrays() {
    py::dict out;
    out["time_s"] = time_;
    // The ids as text (numpy's 'U'), as a user's own arrays would hold them.
    out["radar"] = radar_.attr("astype")("U" + std::to_string(width_));
    out["range_m"] = range_;
    out["azimuth_deg"] = az_;
    if (has_el_) out["elevation_deg"] = el_;
    if (has_h_) out["height_m"] = h_;
    if (has_fl_) out["flight_level"] = fl_;
    if (labels_) out["target"] = target_;
    return out;
  }

 private:
  const std::vector<RadarSite>& sites_;
  bool labels_;
  std::size_t width_ = 1, i_ = 0;
  bool has_el_ = false, has_h_ = false, has_fl_ = false;
  py::array_t<double> time_, range_, az_, el_, h_, fl_;
  py::array_t<std::int64_t> target_;
  py::array radar_;
};

}  // namespace

py::dict arraysOf(const std::vector<pipeline::RadarScan>& scans,
                  const std::vector<RadarSite>& sites, bool labels) {
  std::size_t n = 0;
  for (const pipeline::RadarScan& s : scans) n += s.reports.size();
  ArraysBuilder b(sites, n, labels);
  for (const pipeline::RadarScan& s : scans) {
    const RadarSite& site = sites[static_cast<std::size_t>(s.radar)];
    for (std::size_t k = 0; k < s.reports.size(); ++k) {
      b.add(s.time_s, s.radar, pipeline::fileValues(site, s.reports[k].polar),
            s.labels.empty() ? association::kNoLabel : s.labels[k]);
    }
  }
  return b.arrays();
}

py::dict arraysOf(const std::vector<pipeline::ReportRow>& rows, const std::vector<RadarSite>& sites,
                  bool labels) {
  ArraysBuilder b(sites, rows.size(), labels);
  for (const pipeline::ReportRow& r : rows) b.add(r.time_s, r.radar, r.file, r.label);
  return b.arrays();
}

}  // namespace radreg::python
