#include "radreg/engine/estimator.hpp"

#include <sstream>

#include "radreg/engine/error.hpp"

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
  if (references_received > 0) {
    os << "; " << references_received << " reference reports: " << references_used << " used";
    if (references_rejected_invalid > 0) os << ", " << references_rejected_invalid << " invalid";
    if (references_rejected_duplicate > 0)
      os << ", " << references_rejected_duplicate << " duplicate";
    if (references_rejected_unpaired > 0) os << ", " << references_rejected_unpaired << " unpaired";
  }
  return os.str();
}

void IntakeCounts::validate(const std::string& field) const {
  for (const std::int64_t n :
       {received, used, rejected_invalid, rejected_geometry, rejected_unknown_radar,
        rejected_unpaired, rejected_duplicate, rejected_not_in_unit, references_received,
        references_used, references_rejected_invalid, references_rejected_duplicate,
        references_rejected_unpaired})
    if (n < 0) throw InputError(field, "counts must be >= 0, got " + std::to_string(n));
  if (used + rejected() != received)
    throw InputError(field, "used and rejected reports (" + std::to_string(used) + " + " +
                                std::to_string(rejected()) + ") must add up to the received (" +
                                std::to_string(received) + ")");
  if (references_used + references_rejected_invalid + references_rejected_duplicate +
          references_rejected_unpaired !=
      references_received)
    throw InputError(field, "used and rejected reference reports must add up to the received (" +
                                std::to_string(references_received) + ")");
}

}  // namespace radreg
