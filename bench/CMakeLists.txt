find_package(benchmark REQUIRED)

add_executable(bench_stream_parser stream_parser_bench.cpp)
target_link_libraries(bench_stream_parser PRIVATE behave::oi benchmark::benchmark)
behave_warnings(bench_stream_parser)

add_executable(bench_sim_lockstep sim_lockstep_bench.cpp)
target_link_libraries(bench_sim_lockstep PRIVATE behave::sim benchmark::benchmark)
target_compile_definitions(bench_sim_lockstep PRIVATE BEHAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
behave_warnings(bench_sim_lockstep)
