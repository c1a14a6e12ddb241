radreg_add_library(pipeline
  SOURCES pipeline.cpp
  PUBLIC_DEPS radreg::engine radreg::association radreg::graph)
