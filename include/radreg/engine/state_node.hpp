// A saved state as a tree of named values: what an estimator writes in saveState() and reads
// back in restoreState() (estimator.hpp). The engine defines the tree and no file format;
// pipeline/state_io.hpp writes it as JSON (docs/formats.md, "State files").
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "radreg/engine/estimator.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/types.hpp"

namespace radreg {

class StateNode {
 public:
  using Array = std::vector<StateNode>;
  using Members = std::vector<std::pair<std::string, StateNode>>;  ///< In insertion order.

  StateNode() = default;  ///< Null.
  StateNode(bool v) : v_(v) {}
  StateNode(double v) : v_(v) {}
  StateNode(std::int64_t v) : v_(v) {}
  StateNode(int v) : v_(static_cast<std::int64_t>(v)) {}
  /// Unsigned: a whole number >= 0 that may exceed the signed range (a target label).
  StateNode(std::uint64_t v) : v_(v) {}
  StateNode(std::uint32_t v) : v_(static_cast<std::uint64_t>(v)) {}
  StateNode(std::string v) : v_(std::move(v)) {}
  StateNode(const char* v) : v_(std::string(v)) {}
  StateNode(Array v) : v_(std::move(v)) {}
  StateNode(Members v) : v_(std::move(v)) {}
  /// An array of numbers, and an array of rows.
  static StateNode of(const VecX& v);
  static StateNode of(const MatX& m);
  template <class T>
  static StateNode list(const std::vector<T>& values) {
    Array a;
    a.reserve(values.size());
    for (const T& v : values) a.emplace_back(v);
    return a;
  }
  /// An object of `members`, in that order.
  static StateNode object(std::initializer_list<std::pair<const char*, StateNode>> members);

  bool isNull() const { return std::holds_alternative<std::monostate>(v_); }
  bool isBool() const { return std::holds_alternative<bool>(v_); }
  bool isInteger() const { return std::holds_alternative<std::int64_t>(v_); }
  bool isUnsigned() const { return std::holds_alternative<std::uint64_t>(v_); }
  bool isNumber() const { return std::holds_alternative<double>(v_); }
  bool isString() const { return std::holds_alternative<std::string>(v_); }
  bool isArray() const { return std::holds_alternative<Array>(v_); }
  bool isObject() const { return std::holds_alternative<Members>(v_); }

  /// The value; each asserts its kind.
  bool boolValue() const { return std::get<bool>(v_); }
  std::int64_t integerValue() const { return std::get<std::int64_t>(v_); }
  std::uint64_t unsignedValue() const { return std::get<std::uint64_t>(v_); }
  double numberValue() const { return std::get<double>(v_); }
  const std::string& stringValue() const { return std::get<std::string>(v_); }
  const Array& elements() const { return std::get<Array>(v_); }
  const Members& members() const { return std::get<Members>(v_); }

  /// Appends to an array; sets (adds, or replaces) an object's member.
  StateNode& push(StateNode v);
  StateNode& set(const std::string& key, StateNode v);
  /// The member `key` of an object, or null when there is none (or this is not an object).
  const StateNode* find(const std::string& key) const;

  /// A short text of the value for messages (JSON-like, at most about 40 characters).
  std::string brief() const;

  bool operator==(const StateNode& o) const = default;

 private:
  std::variant<std::monostate, bool, std::int64_t, std::uint64_t, double, std::string, Array,
               Members>
      v_;
};

/// Reads a StateNode: every access names its field path, every object's keys are checked.
/// Each refusal throws InputError whose field is the path ("state.estimator.Y[0][0]") and
/// whose message is "<path>: <what>".
class StateReader {
 public:
  StateReader(const StateNode& node, std::string path) : n_(&node), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const;
  [[noreturn]] void fail(const std::string& what) const { fail("", what); }

  /// This value is an object with exactly `keys`, or also some of `optional`.
  void object(std::initializer_list<const char*> keys,
              std::initializer_list<const char*> optional = {}) const;
  void object(const std::vector<std::string>& keys,
              const std::vector<std::string>& optional = {}) const;
  bool has(const std::string& key) const { return n_->find(key) != nullptr; }
  StateReader at(const std::string& key) const;
  StateReader at(std::size_t i) const;
  const StateNode& node() const { return *n_; }
  const std::string& path() const { return path_; }
  /// The number of entries of an array.
  std::size_t size() const;

  /// A finite number.
  double number() const;
  /// A number, or "inf" and "-inf" for one not known yet.
  double extendedNumber() const;
  /// A time that is null before the first one (then -inf).
  double time() const;
  std::int64_t integer() const;
  std::uint64_t unsignedInteger() const;
  int smallInt(std::int64_t lo, std::int64_t hi) const;
  bool boolean() const;
  std::string string() const;
  VecX vector() const;
  template <int N>
  Eigen::Matrix<double, N, 1> fixed() const {
    const VecX v = vector();
    if (v.size() != N)
      fail("must have " + std::to_string(N) + " values, got " + std::to_string(v.size()));
    return v;
  }
  /// A matrix of `rows` x `cols`, or any size for -1.
  MatX matrix(Eigen::Index rows = -1, Eigen::Index cols = -1) const;
  template <class T>
  std::vector<T> list(T (StateReader::*get)() const) const {
    std::vector<T> out;
    const std::size_t n = size();
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) out.push_back((at(i).*get)());
    return out;
  }
  /// Radar indices (-1 .. the largest RadarIndex).
  std::vector<RadarIndex> radars() const;

 private:
  const StateNode* n_;
  std::string path_;
};

/// The counts as the state file gives them (kIntakeCounts, the references' under
/// "references"), and back; an array of the references' counts (older states) is read too.
StateNode intakeNode(const IntakeCounts& c);
IntakeCounts readIntake(const StateReader& r);
/// A unit's information; a unit without cost (older states) reads with cost NaN.
StateNode localNode(const LocalInformation& li);
LocalInformation readLocal(const StateReader& r);

}  // namespace radreg
