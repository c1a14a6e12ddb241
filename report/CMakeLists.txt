find_package(nlohmann_json 3 REQUIRED)
# The documents of radreg's results (`register --json`, `run --json`, `bound --json`, the map's
# geometry) and their plain-words summaries: the CLI prints them and the Python module returns
# them, from this one rendering. Its public header uses nlohmann-json.
radreg_add_library(report
  SOURCES register_document.cpp run_document.cpp
  PUBLIC_DEPS radreg::sim radreg::pipeline nlohmann_json::nlohmann_json)
