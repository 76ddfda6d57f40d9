# Distributed rendering: the binary-swap compositing with ranks as threads (Google Benchmark), and
# run.py, which runs `softgfx render --distribute` under mpirun for K = 1 … 5 (docs/distributed.md).
add_executable(bench_composite bench_composite.cpp)
target_link_libraries(bench_composite PRIVATE softgfx softgfx_options benchmark::benchmark)
