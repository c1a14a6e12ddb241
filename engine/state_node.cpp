#include "radreg/engine/state_node.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "radreg/engine/error.hpp"

namespace radreg {

StateNode StateNode::of(const VecX& v) {
  Array a;
  a.reserve(static_cast<std::size_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) a.emplace_back(v[i]);
  return a;
}

StateNode StateNode::of(const MatX& m) {
  Array a;
  a.reserve(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(of(VecX(m.row(i).transpose())));
  return a;
}

StateNode StateNode::object(std::initializer_list<std::pair<const char*, StateNode>> members) {
  Members m;
  m.reserve(members.size());
  for (const auto& [k, v] : members) m.emplace_back(k, v);
  return m;
}

StateNode& StateNode::push(StateNode v) {
  Array& a = std::get<Array>(v_);
  a.push_back(std::move(v));
  return a.back();
}

StateNode& StateNode::set(const std::string& key, StateNode v) {
  Members& m = std::get<Members>(v_);
  for (auto& [k, old] : m)
    if (k == key) return old = std::move(v);
  m.emplace_back(key, std::move(v));
  return m.back().second;
}

const StateNode* StateNode::find(const std::string& key) const {
  if (!isObject()) return nullptr;
  for (const auto& [k, v] : members())
    if (k == key) return &v;
  return nullptr;
}

namespace {

void write(std::ostringstream& os, const StateNode& n, std::size_t limit) {
  if (os.tellp() > static_cast<std::streamoff>(limit)) return;
  if (n.isNull()) {
    os << "null";
  } else if (n.isBool()) {
    os << (n.boolValue() ? "true" : "false");
  } else if (n.isInteger()) {
    os << n.integerValue();
  } else if (n.isUnsigned()) {
    os << n.unsignedValue();
  } else if (n.isNumber()) {
    os << n.numberValue();
  } else if (n.isString()) {
    os << '"' << n.stringValue() << '"';
  } else if (n.isArray()) {
    os << '[';
    for (std::size_t i = 0; i < n.elements().size(); ++i) {
      if (i) os << ',';
      write(os, n.elements()[i], limit);
    }
    os << ']';
  } else {
    os << '{';
    bool first = true;
    for (const auto& [k, v] : n.members()) {
      if (!first) os << ',';
      first = false;
      os << '"' << k << "\":";
      write(os, v, limit);
    }
    os << '}';
  }
}

}  // namespace

std::string StateNode::brief() const {
  std::ostringstream os;
  os.precision(17);
  write(os, *this, 40);
  std::string s = os.str();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return "'" + s + "'";
}

void StateReader::fail(const std::string& field, const std::string& what) const {
  const std::string f = field.empty() ? path_ : (path_.empty() ? field : path_ + "." + field);
  throw InputError(f, what);
}

void StateReader::object(std::initializer_list<const char*> keys,
                         std::initializer_list<const char*> optional) const {
  object(std::vector<std::string>(keys.begin(), keys.end()),
         std::vector<std::string>(optional.begin(), optional.end()));
}

void StateReader::object(const std::vector<std::string>& keys,
                         const std::vector<std::string>& optional) const {
  if (!n_->isObject()) fail("must be an object, got " + n_->brief());
  const std::set<std::string> want(keys.begin(), keys.end()), may(optional.begin(), optional.end());
  for (const auto& [k, v] : n_->members())
    if (!want.count(k) && !may.count(k)) fail(k, "is not a field here");
  for (const std::string& k : want)
    if (!has(k)) fail(k, "is missing");
}

StateReader StateReader::at(const std::string& key) const {
  if (!n_->isObject()) fail("must be an object, got " + n_->brief());
  const StateNode* v = n_->find(key);
  if (!v) fail(key, "is missing");
  return StateReader(*v, path_.empty() ? key : path_ + "." + key);
}

StateReader StateReader::at(std::size_t i) const {
  if (i >= size()) fail("has no entry " + std::to_string(i));
  return StateReader(n_->elements()[i], path_ + "[" + std::to_string(i) + "]");
}

std::size_t StateReader::size() const {
  if (!n_->isArray()) fail("must be an array, got " + n_->brief());
  return n_->elements().size();
}

double StateReader::number() const {
  double v = 0.0;
  if (n_->isNumber())
    v = n_->numberValue();
  else if (n_->isInteger())
    v = static_cast<double>(n_->integerValue());
  else if (n_->isUnsigned())
    v = static_cast<double>(n_->unsignedValue());
  else
    fail("must be a number, got " + n_->brief());
  if (!std::isfinite(v)) fail("must be finite");
  return v;
}

double StateReader::extendedNumber() const {
  if (n_->isString()) {
    const std::string& v = n_->stringValue();
    if (v == "inf") return std::numeric_limits<double>::infinity();
    if (v == "-inf") return -std::numeric_limits<double>::infinity();
    fail("must be a number, \"inf\" or \"-inf\", got '" + v + "'");
  }
  return number();
}

double StateReader::time() const {
  if (n_->isNull()) return -std::numeric_limits<double>::infinity();
  return number();
}

std::int64_t StateReader::integer() const {
  if (n_->isInteger()) return n_->integerValue();
  if (n_->isUnsigned() &&
      n_->unsignedValue() <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    return static_cast<std::int64_t>(n_->unsignedValue());
  fail("must be an integer, got " + n_->brief());
}

std::uint64_t StateReader::unsignedInteger() const {
  if (!n_->isUnsigned()) fail("must be a whole number >= 0, got " + n_->brief());
  return n_->unsignedValue();
}

int StateReader::smallInt(std::int64_t lo, std::int64_t hi) const {
  const std::int64_t v = integer();
  if (v < lo || v > hi) {
    std::string what = "must be in [";
    what += std::to_string(lo);
    what += ", ";
    what += std::to_string(hi);
    what += "], got ";
    what += std::to_string(v);
    fail(what);
  }
  return static_cast<int>(v);
}

bool StateReader::boolean() const {
  if (!n_->isBool()) fail("must be true or false, got " + n_->brief());
  return n_->boolValue();
}

std::string StateReader::string() const {
  if (!n_->isString()) fail("must be a string, got " + n_->brief());
  return n_->stringValue();
}

VecX StateReader::vector() const {
  const std::size_t n = size();
  VecX v(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) v[static_cast<Eigen::Index>(i)] = at(i).number();
  return v;
}

MatX StateReader::matrix(Eigen::Index rows, Eigen::Index cols) const {
  const std::size_t n = size();
  MatX m;
  for (std::size_t i = 0; i < n; ++i) {
    const VecX r = at(i).vector();
    if (i == 0) m.resize(static_cast<Eigen::Index>(n), r.size());
    if (r.size() != m.cols())
      at(i).fail("must have " + std::to_string(m.cols()) + " values like the first row, got " +
                 std::to_string(r.size()));
    m.row(static_cast<Eigen::Index>(i)) = r.transpose();
  }
  if ((rows >= 0 && m.rows() != rows) || (cols >= 0 && m.cols() != cols))
    fail("must be " + std::to_string(rows) + " x " + std::to_string(cols) + ", got " +
         std::to_string(m.rows()) + " x " + std::to_string(m.cols()));
  return m;
}

std::vector<RadarIndex> StateReader::radars() const {
  std::vector<RadarIndex> out;
  for (std::size_t i = 0, n = size(); i < n; ++i)
    out.push_back(
        static_cast<RadarIndex>(at(i).smallInt(-1, std::numeric_limits<RadarIndex>::max())));
  return out;
}

StateNode intakeNode(const IntakeCounts& c) {
  StateNode out = StateNode::Members{}, refs = StateNode::Members{};
  for (const IntakeCountField& f : kIntakeCounts)
    (f.reference ? refs : out).set(f.name, c.*f.member);
  out.set("references", std::move(refs));
  return out;
}

IntakeCounts readIntake(const StateReader& r) {
  std::vector<std::string> radar_keys, reference_keys;
  for (const IntakeCountField& f : kIntakeCounts)
    (f.reference ? reference_keys : radar_keys).push_back(f.name);
  radar_keys.push_back("references");
  r.object(radar_keys);
  IntakeCounts c;
  const StateReader refs = r.at("references");
  // States written before the counts had one list give the references as an array in
  // kIntakeCounts' order.
  const bool listed = refs.node().isArray();
  if (listed && refs.size() != reference_keys.size())
    refs.fail("must be [received, used, rejected_invalid, rejected_duplicate, rejected_unpaired]");
  if (!listed) refs.object(reference_keys);
  std::size_t k = 0;
  for (const IntakeCountField& f : kIntakeCounts) {
    if (!f.reference)
      c.*f.member = r.at(f.name).integer();
    else
      c.*f.member = listed ? refs.at(k++).integer() : refs.at(f.name).integer();
  }
  return c;
}

StateNode localNode(const LocalInformation& li) {
  StateNode j = StateNode::object({{"radars", StateNode::list(li.radars)},
                                   {"Y", StateNode::of(li.Y)},
                                   {"y", StateNode::of(li.y)},
                                   {"measurements", li.measurements}});
  if (!std::isnan(li.cost)) {
    j.set("cost", li.cost);
    j.set("residual_dof", li.residual_dof);
  }
  return j;
}

LocalInformation readLocal(const StateReader& r) {
  r.object({"radars", "Y", "y", "measurements"}, {"cost", "residual_dof"});
  LocalInformation li;
  li.radars = r.at("radars").radars();
  li.Y = r.at("Y").matrix();
  li.y = r.at("y").vector();
  li.measurements = r.at("measurements").integer();
  // States written before the residual test have no cost: it stays not known (NaN).
  if (r.has("cost") != r.has("residual_dof")) r.fail("cost and residual_dof go together");
  if (r.has("cost")) {
    li.cost = r.at("cost").number();
    li.residual_dof = r.at("residual_dof").integer();
    if (li.residual_dof < 0) r.at("residual_dof").fail("must be >= 0");
  } else {
    li.cost = std::numeric_limits<double>::quiet_NaN();
  }
  return li;
}

}  // namespace radreg
