find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(radreg main.cpp paper.cpp report.cpp)
target_link_libraries(radreg PRIVATE radreg::sim CLI11::CLI11 nlohmann_json::nlohmann_json
                                     spdlog::spdlog)
radreg_warnings(radreg)
# The tool finds the shipped scenarios and the plot script in the source tree when run from
# the build tree, and in the installed share directory otherwise.
target_compile_definitions(radreg PRIVATE
  RADREG_DEFAULT_SCENARIO_DIR="$<IF:$<BOOL:${RADREG_INSTALLED_PATHS}>,${CMAKE_INSTALL_FULL_DATADIR}/radreg/scenarios,${PROJECT_SOURCE_DIR}/scenarios>"
  RADREG_DEFAULT_PLOT_SCRIPT="$<IF:$<BOOL:${RADREG_INSTALLED_PATHS}>,${CMAKE_INSTALL_FULL_DATADIR}/radreg/plot_paper.py,${CMAKE_CURRENT_SOURCE_DIR}/plot_paper.py>")
install(TARGETS radreg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES plot_paper.py DESTINATION ${CMAKE_INSTALL_DATADIR}/radreg)
