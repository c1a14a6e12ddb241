radreg_add_library(pipeline
  SOURCES pipeline.cpp reports_csv.cpp
  PUBLIC_DEPS radreg::engine radreg::association radreg::graph)
