// The byte form of a Monte Carlo run's result (sim/detail/run_result.hpp). One field list,
// `fields()`, serves both directions, so that what is written is what is read.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

#include "detail/run_result.hpp"
#include "radreg/engine/error.hpp"

namespace radreg::sim::detail {
namespace {

// A field added to one of these structs must be added to its list below as well.
static_assert(sizeof(association::FrontEndCounts) == 11 * sizeof(std::int64_t));

constexpr std::uint32_t kMagic = 0x52524d43;  // "RRMC"
constexpr std::uint32_t kVersion = 1;

// The field lists, before the archives that call them.
template <typename Ar>
void fields(Ar& ar, BiasEstimate& e) {
  ar(e.status, e.mean, e.sigma, e.observable, e.applied, e.rank, e.condition);
}
template <typename Ar>
void fields(Ar& ar, IntakeCounts& c) {
  for (const IntakeCountField& f : kIntakeCounts) ar(c.*f.member);
}
template <typename Ar>
void fields(Ar& ar, association::FrontEndCounts& c) {
  ar(c.received, c.used, c.unassociated, c.not_aligned, c.rejected_inconsistent, c.rejected_invalid,
     c.rejected_geometry, c.rejected_unknown_radar, c.rejected_out_of_order, c.rejected_duplicate,
     c.pending);
}
template <typename Ar>
void fields(Ar& ar, graph::EdgeTest& t) {
  ar(t.kind, t.a, t.b, t.pairs, t.chi2, t.dof, t.threshold, t.alarm, t.cycle, t.time_s);
}
template <typename Ar>
void fields(Ar& ar, graph::ConsistencyReport& c) {
  ar(c.tests, c.suspects, c.alarm);
}
template <typename Ar>
void fields(Ar& ar, MotionConsistency& m) {
  ar(m.chi2, m.dof, m.p_value, m.alpha, m.flagged, m.targets, m.targets_flagged);
}
template <typename Ar>
void fields(Ar& ar, Bounds& b) {
  ar(b.static_sigma, b.dynamic_sigma, b.static_status, b.dynamic_status);
}
template <typename Ar>
void fields(Ar& ar, EdgeReport& e) {
  ar(e.a, e.b, e.common_target_scans, e.min_eigenvalue);
}
template <typename Ar>
void fields(Ar& ar, PairScore& p) {
  ar(p.a, p.b, p.true_links, p.false_links, p.missed_links);
}
template <typename Ar>
void fields(Ar& ar, association::Divergence& d) {
  ar(d.time_s, d.radar, d.statistic, d.threshold);
}
template <typename Ar>
void fields(Ar& ar, RunResult& r) {
  ar(r.final_estimate, r.nees, r.series, r.raw_sq, r.comp_sq, r.reports, r.intake, r.consistency,
     r.motion, r.run_bounds, r.edges, r.component_of, r.components, r.pairs, r.fe_counts,
     r.divergences, r.convergence_scans, r.gospa_before, r.gospa_after, r.dup_before, r.dup_after,
     r.pictures, r.picture, r.picture_before);
}

class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}
  template <typename... T>
  void operator()(const T&... v) {
    (put(v), ...);
  }

 private:
  template <typename T>
  void raw(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.append(b, sizeof(T));
  }
  void put(double v) { raw(v); }
  void put(bool v) { raw(static_cast<std::uint8_t>(v ? 1 : 0)); }
  void put(int v) { raw(static_cast<std::int64_t>(v)); }
  void put(std::int64_t v) { raw(v); }
  template <typename E>
  requires std::is_enum_v<E>
  void put(E v) { raw(static_cast<std::int64_t>(v)); }
  template <typename T, int R, int C>
  void put(const Eigen::Matrix<T, R, C>& m) {
    raw(static_cast<std::int64_t>(m.rows()));
    raw(static_cast<std::int64_t>(m.cols()));
    for (Eigen::Index i = 0; i < m.size(); ++i) put(m.data()[i]);
  }
  template <typename T>
  void put(const std::vector<T>& v) {
    raw(static_cast<std::int64_t>(v.size()));
    for (const auto& x : v) put(static_cast<const T&>(x));
  }
  void put(const std::vector<bool>& v) {
    raw(static_cast<std::int64_t>(v.size()));
    for (bool x : v) put(x);
  }
  template <typename T>
  void put(const std::optional<T>& v) {
    put(v.has_value());
    if (v) put(*v);
  }
  void put(const std::array<double, 5>& a) {
    for (double x : a) put(x);
  }
  template <typename S>
  requires std::is_class_v<S>
  void put(const S& s) {
    fields(*this, const_cast<S&>(s));  // the writer only reads
  }

  std::string& out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename... T>
  void operator()(T&... v) {
    (get(v), ...);
  }
  bool atEnd() const { return pos_ == in_.size(); }
  std::int64_t size() {
    const auto n = raw<std::int64_t>();
    // Every element takes at least one byte: a larger count is not a count of this message.
    if (n < 0 || static_cast<std::uint64_t>(n) > in_.size() - pos_)
      throw Error("run results: a count of " + std::to_string(n) + " at byte " +
                  std::to_string(pos_) + " is larger than the message");
    return n;
  }
  template <typename T>
  T raw() {
    if (in_.size() - pos_ < sizeof(T))
      throw Error("run results: the message ends early, at byte " + std::to_string(pos_) + " of " +
                  std::to_string(in_.size()));
    T v;
    std::memcpy(&v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

 private:
  void get(double& v) { v = raw<double>(); }
  void get(bool& v) { v = raw<std::uint8_t>() != 0; }
  void get(int& v) {
    const auto x = raw<std::int64_t>();
    if (x < INT32_MIN || x > INT32_MAX)
      throw Error("run results: " + std::to_string(x) + " is not an int");
    v = static_cast<int>(x);
  }
  void get(std::int64_t& v) { v = raw<std::int64_t>(); }
  template <typename E>
  requires std::is_enum_v<E>
  void get(E& v) { v = static_cast<E>(raw<std::int64_t>()); }
  template <typename T, int R, int C>
  void get(Eigen::Matrix<T, R, C>& m) {
    const auto rows = size(), cols = size();
    if ((R != Eigen::Dynamic && rows != R) || (C != Eigen::Dynamic && cols != C))
      throw Error("run results: a " + std::to_string(rows) + " x " + std::to_string(cols) +
                  " matrix where a " + std::to_string(R) + " x " + std::to_string(C) +
                  " one belongs (-1: any)");
    if (cols > 0 && rows > static_cast<std::int64_t>(in_.size()) / cols)
      throw Error("run results: a " + std::to_string(rows) + " x " + std::to_string(cols) +
                  " matrix is larger than the message");
    m.resize(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) get(m.data()[i]);
  }
  template <typename T>
  void get(std::vector<T>& v) {
    v.resize(static_cast<std::size_t>(size()));
    for (auto& x : v) get(x);
  }
  void get(std::vector<bool>& v) {
    v.resize(static_cast<std::size_t>(size()));
    for (std::size_t i = 0; i < v.size(); ++i) {
      bool x = false;
      get(x);
      v[i] = x;
    }
  }
  template <typename T>
  void get(std::optional<T>& v) {
    bool has = false;
    get(has);
    if (!has) {
      v.reset();
      return;
    }
    v.emplace();
    get(*v);
  }
  void get(std::array<double, 5>& a) {
    for (double& x : a) get(x);
  }
  template <typename S>
  requires std::is_class_v<S>
  void get(S& s) { fields(*this, s); }

  std::string_view in_;
  std::size_t pos_ = 0;
};

void check(bool ok, int index, const char* what) {
  if (!ok) throw Error("run results: run " + std::to_string(index) + ": " + what);
}

bool inRange(int v, int n) { return v >= 0 && v < n; }

// What the summary indexes by: sizes and radar indices that fit the study.
void checkShape(const RunResult& r, int index, const RunShape& s) {
  const int dim = kBiasDim * s.radars;
  const BiasEstimate& e = r.final_estimate;
  check(static_cast<int>(e.status) >= 0 && static_cast<int>(e.status) < kSolveStatusCount, index,
        "status");
  check(e.mean.size() == dim && e.sigma.size() == dim &&
            static_cast<int>(e.observable.size()) == dim &&
            static_cast<int>(e.applied.size()) == dim,
        index, "estimate size");
  check(r.series.size() == 0 || (r.series.rows() == s.scans && r.series.cols() == dim), index,
        "time series size");
  check(r.raw_sq.size() == s.radars && r.comp_sq.size() == s.radars && r.reports.size() == s.radars,
        index, "per-radar sizes");
  // One component index per radar; run 0's are the graph the summary reports, so it must
  // have them. At most one component per radar.
  check(
      (index != 0 && r.component_of.empty()) || static_cast<int>(r.component_of.size()) == s.radars,
      index, "component list size");
  check(r.components >= 0 && r.components <= s.radars, index, "component count");
  for (int c : r.component_of) check(inRange(c, r.components), index, "component index");
  for (const auto& t : r.consistency.tests) {
    check(static_cast<int>(t.kind) >= 0 && static_cast<int>(t.kind) <= 4, index, "test kind");
    check(inRange(t.a, s.radars) && inRange(t.b, s.radars), index, "test radar");
    for (RadarIndex c : t.cycle) check(inRange(c, s.radars), index, "cycle radar");
  }
  for (RadarIndex a : r.consistency.suspects) check(inRange(a, s.radars), index, "suspect");
  if (r.run_bounds) {
    check(r.run_bounds->static_sigma.size() == dim && r.run_bounds->dynamic_sigma.size() == dim,
          index, "bound size");
    for (SolveStatus st : {r.run_bounds->static_status, r.run_bounds->dynamic_status})
      check(static_cast<int>(st) >= 0 && static_cast<int>(st) <= 3, index, "bound status");
  }
  for (const auto& ed : r.edges)
    check(inRange(ed.a, s.radars) && inRange(ed.b, s.radars), index, "edge radar");
  for (const auto& p : r.pairs)
    check(inRange(p.a, s.radars) && inRange(p.b, s.radars), index, "pair radar");
  for (const auto& d : r.divergences) check(inRange(d.radar, s.radars), index, "divergence radar");
}

}  // namespace

void appendRun(std::string& out, int index, const RunResult& run) {
  Writer w(out);
  const auto magic = static_cast<std::int64_t>(kMagic) << 32 | kVersion;
  w(magic, index, run);
}

std::vector<std::pair<int, RunResult>> readRuns(std::string_view bytes, const RunShape& shape) {
  std::vector<std::pair<int, RunResult>> out;
  Reader rd(bytes);
  const auto magic = static_cast<std::int64_t>(kMagic) << 32 | kVersion;
  while (!rd.atEnd()) {
    if (rd.raw<std::int64_t>() != magic)
      throw Error("run results: not a run of this program's version");
    int index = 0;
    RunResult r;
    rd(index, r);
    check(inRange(index, shape.runs), index, "run index");
    checkShape(r, index, shape);
    out.emplace_back(index, std::move(r));
  }
  return out;
}

}  // namespace radreg::sim::detail
