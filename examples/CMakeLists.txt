# A program that uses softgfx as an installed package:
#   cmake --install build --prefix PREFIX
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
cmake_minimum_required(VERSION 3.25)
project(softgfx_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(softgfx 0.1 REQUIRED)
add_executable(rotate_square rotate_square.cpp)
target_link_libraries(rotate_square PRIVATE softgfx::softgfx)
add_executable(render_cornell render_cornell.cpp)
target_link_libraries(render_cornell PRIVATE softgfx::softgfx)
