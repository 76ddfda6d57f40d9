# Scene stage: the JSON reader with its mesh loading, tessellation (vertex normals, the closed
# test) and the reflection models per shading point, float fast path against double.
add_executable(bench_scene bench_scene.cpp)
target_compile_definitions(bench_scene PRIVATE SOFTGFX_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/scenes")
target_link_libraries(bench_scene PRIVATE softgfx softgfx_options benchmark::benchmark)

# The preparation against the BVH in thread CPU time, one fresh process a run (prepare_cpu.py).
add_executable(prepare_cpu prepare_cpu.cpp)
target_link_libraries(prepare_cpu PRIVATE softgfx softgfx_options)
