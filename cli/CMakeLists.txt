find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(radreg main.cpp asterix_dump.cpp asterix_input.cpp bound.cpp campaign.cpp common.cpp generate.cpp
                      output.cpp paper.cpp process.cpp register.cpp run.cpp
                      serve.cpp simulate.cpp study.cpp)
target_link_libraries(radreg PRIVATE radreg::sim radreg::report radreg::service CLI11::CLI11 nlohmann_json::nlohmann_json
                                     spdlog::spdlog)
radreg_warnings(radreg)
radreg_precompile(radreg)
if(RADREG_HAVE_MPI)
  target_link_libraries(radreg PRIVATE radreg::sim_mpi)
  target_compile_definitions(radreg PRIVATE RADREG_HAVE_MPI=1)
endif()
# Installed, the tool finds its scenarios and plot script in <prefix>/share/radreg, next to
# its bin/; run from the build tree, in the source tree.
target_compile_definitions(radreg PRIVATE
  RADREG_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  RADREG_SOURCE_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_paper.py"
  RADREG_SOURCE_MAP_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_map.py"
  RADREG_SOURCE_CAMPAIGN_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_campaign.py"
  RADREG_SOURCE_WEB_DIR="${PROJECT_SOURCE_DIR}/service/web"
  RADREG_INSTALL_DATA_SUBDIR="${CMAKE_INSTALL_DATADIR}/radreg")
install(TARGETS radreg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES plot_paper.py plot_map.py plot_campaign.py DESTINATION ${CMAKE_INSTALL_DATADIR}/radreg)
