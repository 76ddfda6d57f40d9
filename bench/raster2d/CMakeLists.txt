# 2D raster benchmarks: the softgfx library on ../shared/bench/prims2d.txt.gz (Google Benchmark)
# and the side-by-side comparison with Cairo (CAIRO_ANTIALIAS_NONE) and AGG (aliased).
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(AGG REQUIRED IMPORTED_TARGET libagg)

add_executable(bench_raster2d bench_raster2d.cpp)
target_link_libraries(bench_raster2d PRIVATE softgfx softgfx_options benchmark::benchmark ZLIB::ZLIB)

add_executable(compare_raster2d compare_raster2d.cpp)
target_link_libraries(compare_raster2d PRIVATE softgfx softgfx_options ZLIB::ZLIB PkgConfig::CAIRO PkgConfig::AGG)
# AGG's rasterizer_scanline_aa::add_path reads vertices through an out-parameter interface that
# GCC cannot prove initialised (agg_rasterizer_scanline_aa.h:169).
target_compile_options(compare_raster2d PRIVATE -Wno-maybe-uninitialized)

# SVG loading speed on a generated 100 000-line drawing (docs/raster2d-bench.md).
add_executable(svg_load svg_load.cpp)
target_link_libraries(svg_load PRIVATE softgfx softgfx_options)
