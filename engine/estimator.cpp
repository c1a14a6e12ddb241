#include "radreg/engine/estimator.hpp"

#include <sstream>

namespace radreg {

std::string IntakeCounts::summary() const {
  std::ostringstream os;
  os << received << " reports: " << used << " used, " << rejected() << " rejected";
  if (rejected() > 0) {
    os << " (";
    const char* sep = "";
    auto part = [&](std::int64_t n, const char* what) {
      if (n == 0) return;
      os << sep << n << " " << what;
      sep = ", ";
    };
    part(rejected_invalid, "invalid");
    part(rejected_geometry, "outside the model's geometry");
    part(rejected_unknown_radar, "unknown radar");
    part(rejected_unpaired, "unpaired");
    part(rejected_duplicate, "duplicate");
    part(rejected_not_in_unit, "not in unit");
    os << ")";
  }
  return os.str();
}

}  // namespace radreg
