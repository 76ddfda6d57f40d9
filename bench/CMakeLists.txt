# Benchmarks: one subfolder per area, each with its own CMakeLists.txt (guarded, so a missing or
# unfinished area never breaks the others).
find_package(benchmark REQUIRED)
foreach(area raster2d geometry curves scene render trace radiosity distribute)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
