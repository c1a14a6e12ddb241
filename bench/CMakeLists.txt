find_package(benchmark REQUIRED)
add_executable(registration_bench registration_bench.cpp)
target_link_libraries(registration_bench PRIVATE radreg::sim benchmark::benchmark)
target_compile_definitions(registration_bench PRIVATE
  RADREG_BENCH_SCENARIO="${RADREG_SCENARIO_DIR}/paper-4.2-L5km.yaml")
radreg_warnings(registration_bench)

add_executable(network_bench network_bench.cpp)
target_link_libraries(network_bench PRIVATE radreg::sim TBB::tbb)
radreg_warnings(network_bench)

add_executable(association_bench association_bench.cpp)
target_link_libraries(association_bench PRIVATE radreg::sim TBB::tbb)
radreg_warnings(association_bench)

add_executable(dynamic_bench dynamic_bench.cpp)
target_link_libraries(dynamic_bench PRIVATE radreg::sim)
target_compile_definitions(dynamic_bench PRIVATE
  RADREG_BENCH_SCENARIO="${RADREG_SCENARIO_DIR}/paper-4.2-L5km.yaml")
radreg_warnings(dynamic_bench)

add_executable(soak_bench soak_bench.cpp)
target_link_libraries(soak_bench PRIVATE radreg::pipeline)
radreg_warnings(soak_bench)

add_executable(campaign_bench campaign_bench.cpp)
target_link_libraries(campaign_bench PRIVATE radreg::sim TBB::tbb)
target_compile_definitions(campaign_bench PRIVATE RADREG_BENCH_SCENARIO_DIR="${RADREG_SCENARIO_DIR}")
radreg_warnings(campaign_bench)

add_executable(solve_bench solve_bench.cpp)
target_link_libraries(solve_bench PRIVATE radreg::sim benchmark::benchmark)
target_include_directories(solve_bench PRIVATE ${PROJECT_SOURCE_DIR})  # engine/detail
radreg_warnings(solve_bench)

if(TARGET radreg)
  # Spawns the tool (tests/tool_runner.hpp: an argument vector, no shell).
  add_executable(memory_bench memory_bench.cpp)
  target_include_directories(memory_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(memory_bench PRIVATE RADREG_TOOL="$<TARGET_FILE:radreg>"
                             RADREG_BENCH_SCENARIO_DIR="${RADREG_SCENARIO_DIR}")
  add_dependencies(memory_bench radreg)
  radreg_warnings(memory_bench)
endif()

add_executable(intake_bench intake_bench.cpp)
target_link_libraries(intake_bench PRIVATE radreg::sim benchmark::benchmark)
target_include_directories(intake_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # the generator
target_compile_definitions(intake_bench PRIVATE
  RADREG_BENCH_SCENARIO="${RADREG_SCENARIO_DIR}/network-wgs84.yaml")
radreg_warnings(intake_bench)
