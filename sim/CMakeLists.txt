radreg_add_library(sim
  SOURCES asterix_writer.cpp association_score.cpp campaign.cpp generator.cpp monte_carlo.cpp monte_carlo_run.cpp monte_carlo_reduce.cpp
          run_record.cpp
          scenario.cpp scenario_io.cpp simulator.cpp sweep.cpp
  PUBLIC_DEPS radreg::engine radreg::association radreg::graph radreg::pipeline)

# The campaign runner over MPI: its own library, so that the others (and their consumers) never
# need MPI.
if(RADREG_HAVE_MPI)
  add_library(radreg_sim_mpi mpi_campaign.cpp)
  add_library(radreg::sim_mpi ALIAS radreg_sim_mpi)
  set_target_properties(radreg_sim_mpi PROPERTIES EXPORT_NAME sim_mpi OUTPUT_NAME radreg_sim_mpi
                                                  POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(radreg_sim_mpi PUBLIC radreg::sim PRIVATE MPI::MPI_CXX)
  radreg_warnings(radreg_sim_mpi)
  install(TARGETS radreg_sim_mpi EXPORT radreg-sim_mpi-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT radreg-sim_mpi-targets NAMESPACE radreg::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/radreg)
endif()
