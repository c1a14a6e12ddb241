# An embedder of the engine alone: it finds only that component of the installed package, and
# must configure and build without oneTBB and yaml-cpp (run.sh turns both off).
cmake_minimum_required(VERSION 3.25)
project(radreg_engine_consumer LANGUAGES CXX)
find_package(radreg 0.1 REQUIRED COMPONENTS engine)
if(TARGET radreg::sim OR TARGET radreg::graph)
  message(FATAL_ERROR "COMPONENTS engine loaded more than the engine")
endif()
add_executable(engine_consumer main.cpp)
target_link_libraries(engine_consumer PRIVATE radreg::engine)
