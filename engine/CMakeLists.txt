radreg_add_library(engine
  SOURCES bias_model.cpp bounds.cpp compensation.cpp estimator.cpp geometry.cpp information.cpp
          network.cpp network_estimator.cpp network_solve.cpp network_schedule.cpp
          scan_fusion.cpp target_grouping.cpp pairwise_estimator.cpp prior.cpp solver.cpp statistics.cpp
          askf_estimator.cpp clock_gauge.cpp dynamic_estimator.cpp dynamic_state.cpp target_information.cpp target_observations.cpp divergence.cpp motion.cpp
          target_scan.cpp radar_pair_graph.cpp state_node.cpp estimator_state.cpp atmosphere.cpp
  PUBLIC_DEPS Eigen3::Eigen Boost::headers)  # Boost.Graph in radar_pair_graph.hpp
