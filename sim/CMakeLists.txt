radreg_add_library(sim
  SOURCES asterix_writer.cpp association_score.cpp generator.cpp monte_carlo.cpp scenario.cpp scenario_io.cpp simulator.cpp
  PUBLIC_DEPS radreg::engine radreg::association radreg::graph radreg::pipeline
  PRIVATE_DEPS TBB::tbb yaml-cpp)
