cmake_minimum_required(VERSION 3.25)
project(radreg VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Registration of 3-D radar networks: estimation and removal of systematic errors")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RADREG_BUILD_CLI "Build the radreg command-line tool" ON)
option(RADREG_BUILD_TESTS "Build the tests" ON)
option(RADREG_BUILD_BENCH "Build the benchmarks" ON)
option(RADREG_WERROR "Warnings are errors on radreg's own code" ON)
set(RADREG_SANITIZE "" CACHE STRING
    "Build everything with sanitizers: 'address,undefined' or 'thread' (default: none)")
option(RADREG_FUZZ "Build the libFuzzer targets fuzz_* beside the tests (needs clang; everything is
       built with ASan+UBSan and coverage instrumentation)" OFF)
option(RADREG_PCH "Precompiled headers (Eigen, the standard library, GoogleTest) per target" ON)
option(RADREG_MPI "Campaigns over MPI (mpirun -np P radreg campaign), when MPI is found" ON)
option(RADREG_PYTHON "The Python module radreg (pybind11), when pybind11, Python's headers and
       numpy are found" ON)

# Sanitizers apply to every target, so that the libraries the tests link are checked too.
# GCC's -fsanitize=undefined leaves out float-cast-overflow (a double too large for an int),
# which is named here.
if(RADREG_SANITIZE STREQUAL "address,undefined")
  set(RADREG_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow
                             -fno-sanitize-recover=all)
elseif(RADREG_SANITIZE STREQUAL "thread")
  set(RADREG_SANITIZER_FLAGS -fsanitize=thread)
elseif(NOT RADREG_SANITIZE STREQUAL "")
  message(FATAL_ERROR "RADREG_SANITIZE must be 'address,undefined' or 'thread', got '${RADREG_SANITIZE}'")
endif()
if(RADREG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RADREG_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  set(RADREG_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow
                             -fno-sanitize-recover=all)
  # libFuzzer's coverage on the code the fuzz targets explore: the libraries and the targets
  # (radreg_add_library, tests/fuzz), not the unit tests and the tool, which it would only slow.
  set(RADREG_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()
if(RADREG_SANITIZER_FLAGS)
  # Line tables (-g1): what the sanitizers' stack traces need, at a fraction of the build time
  # of full debug information.
  add_compile_options(${RADREG_SANITIZER_FLAGS} -fno-omit-frame-pointer -g1)
  add_link_options(${RADREG_SANITIZER_FLAGS})
endif()

include(GNUInstallDirs)
include(cmake/RadregHelpers.cmake)
# With -DBUILD_SHARED_LIBS=ON the installed radreg finds its libraries next to it in the prefix.
if(BUILD_SHARED_LIBS AND NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)  # Boost.Math (header-only) for chi-square quantiles
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
set(RADREG_HAVE_MPI OFF)
if(RADREG_MPI AND NOT RADREG_FUZZ)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(RADREG_HAVE_MPI ON)
  else()
    message(STATUS "radreg: MPI not found; radreg campaign runs in one process")
  endif()
endif()

# Public headers live in include/radreg/<folder>/ and are included as "radreg/<folder>/x.hpp",
# in the tree and once installed; private headers stay beside their sources (<folder>/detail/).
set(RADREG_BUILD_INCLUDE_DIR ${PROJECT_SOURCE_DIR}/include)

set(RADREG_SCENARIO_DIR ${PROJECT_SOURCE_DIR}/scenarios)

add_subdirectory(engine)
add_subdirectory(association)
add_subdirectory(graph)
add_subdirectory(pipeline)
add_subdirectory(service)
add_subdirectory(sim)
add_subdirectory(report)
if(RADREG_PYTHON AND NOT RADREG_FUZZ)
  add_subdirectory(python)
endif()
if(RADREG_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(RADREG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RADREG_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Package: components engine, association, graph, pipeline, service, sim and, built with MPI, sim_mpi
# (radreg::<component>), with a
# config file that loads the components asked for and finds only their dependencies.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/radregConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/radregConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/radreg)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/radregConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/radregConfig.cmake ${PROJECT_BINARY_DIR}/radregConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/radreg)
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/radreg/scenarios)
install(FILES include/radreg/radreg.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/radreg)
