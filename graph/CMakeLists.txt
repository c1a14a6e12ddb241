radreg_add_library(graph
  SOURCES consistency.cpp edge_monitor.cpp graph_fusion.cpp radar_graph.cpp tbb_parallel.cpp
  PUBLIC_DEPS radreg::engine Boost::headers
  PRIVATE_DEPS TBB::tbb)
