#include "radreg/engine/information.hpp"

#include <cassert>

namespace radreg {

BiasInformation::BiasInformation(int num_radars)
    : Y(MatX::Zero(kBiasDim * num_radars, kBiasDim * num_radars)),
      y(VecX::Zero(kBiasDim * num_radars)) {}

void BiasInformation::merge(const BiasInformation& other) {
  assert(other.dim() == dim());
  Y += other.Y;
  y += other.y;
  measurements += other.measurements;
}

}  // namespace radreg
