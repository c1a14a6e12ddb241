radreg_add_library(association
  SOURCES assignment.cpp front_end.cpp front_end_pairs.cpp front_end_state.cpp options.cpp local_track.cpp revolution.cpp tracker.cpp
  PUBLIC_DEPS radreg::engine
  PRIVATE_DEPS Boost::headers)
