// A radar's ASTERIX identity, the one thing a sites file or scenario says about ASTERIX.
#pragma once

#include <cstdint>

namespace radreg::pipeline {

/// A radar's ASTERIX data source identifier (I048/010).
struct AsterixSource {
  std::uint8_t sac = 0, sic = 0;
};

}  // namespace radreg::pipeline
