find_package(benchmark REQUIRED)

add_executable(bench_stream_parser stream_parser_bench.cpp)
target_link_libraries(bench_stream_parser PRIVATE behave::oi benchmark::benchmark)
behave_warnings(bench_stream_parser)
