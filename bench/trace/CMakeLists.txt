# Ray tracing benchmarks: Google Benchmark micro-benchmarks of the BVH, and the side-by-side
# comparison with Embree 3 on identical primary rays (built only when Embree is installed:
# scripts/bootstrap --bench).
add_executable(bench_trace bench_trace.cpp)
target_link_libraries(bench_trace PRIVATE softgfx softgfx_options benchmark::benchmark nlohmann_json::nlohmann_json)

find_package(embree 3 QUIET)
if(embree_FOUND)
  add_executable(trace_vs_embree trace_vs_embree.cpp)
  target_link_libraries(trace_vs_embree PRIVATE softgfx softgfx_options embree nlohmann_json::nlohmann_json)
  add_executable(build_vs_embree build_vs_embree.cpp)
  target_link_libraries(build_vs_embree PRIVATE softgfx softgfx_options embree nlohmann_json::nlohmann_json)
else()
  message(STATUS "bench/trace: Embree 3 not found, trace_vs_embree is not built (scripts/bootstrap --bench)")
endif()
