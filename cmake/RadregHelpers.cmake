# radreg_add_library(<folder> SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# One library per source folder, exported as radreg::<folder> (the package component <folder>),
# headers installed under include/radreg/<folder>, warnings as errors on our own code only.
# Static by default; -DBUILD_SHARED_LIBS=ON builds shared libraries.
function(radreg_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(RADREG_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Eigen and the standard library parsed once per target, not once per source file (2 s of each
# file's compile; docs/performance.md, 2026-12-24). -DRADREG_PCH=OFF compiles without.
function(radreg_precompile target)
  if(RADREG_PCH)
    target_precompile_headers(${target} PRIVATE <algorithm> <cmath> <map> <memory> <string>
                                                <vector> <Eigen/Dense>)
  endif()
endfunction()

function(radreg_add_library folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target radreg_${folder})
  add_library(${target} ${ARG_SOURCES})
  add_library(radreg::${folder} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${folder} OUTPUT_NAME radreg_${folder}
                                             POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${RADREG_BUILD_INCLUDE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  radreg_warnings(${target})
  if(RADREG_FUZZ_COVERAGE)
    target_compile_options(${target} PRIVATE ${RADREG_FUZZ_COVERAGE})
  endif()
  radreg_precompile(${target})
  file(GLOB headers ${PROJECT_SOURCE_DIR}/include/radreg/${folder}/*.hpp)
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/radreg/${folder})
  # One export set per library: the package's components (radregConfig.cmake loads those asked
  # for, with their own dependencies only).
  install(TARGETS ${target} EXPORT radreg-${folder}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT radreg-${folder}-targets NAMESPACE radreg::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/radreg)
endfunction()
