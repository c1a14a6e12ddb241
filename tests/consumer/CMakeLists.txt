# A project that embeds radreg from its installed package, as a user's would.
cmake_minimum_required(VERSION 3.25)
project(radreg_consumer LANGUAGES CXX)
find_package(radreg 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE radreg::engine radreg::pipeline radreg::service radreg::sim radreg::report)
