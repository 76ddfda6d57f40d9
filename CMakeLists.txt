cmake_minimum_required(VERSION 3.25)
project(softgfx VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "The classical computer-graphics pipeline in software")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SOFTGFX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SOFTGFX_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(SOFTGFX_WERROR "Treat warnings as errors" OFF)
option(SOFTGFX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SOFTGFX_FUZZ "Build the libFuzzer targets of fuzz/ (clang; see docs/fuzzing.md)" OFF)
option(SOFTGFX_MPI "render --distribute with MPI when FindMPI finds it (docs/distributed.md)" ON)
set(SOFTGFX_ARCH "x86-64-v3" CACHE STRING
    "Value for -march (x86-64-v3 = AVX2/FMA, Haswell and later; 'native' or 'x86-64' also work)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(EMSCRIPTEN)
  include(cmake/wasm_dependencies.cmake)  # the `wasm` preset: the same targets, built from sources
else()
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(pugixml CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
# OpenEXR's headers only where they are used (the EXR writer and its tests), as system headers,
# so that the other sources compile with the same flags as before (and hit the compiler cache).
find_path(SOFTGFX_OPENEXR_INCLUDE ImfHeader.h PATH_SUFFIXES OpenEXR REQUIRED)
find_path(SOFTGFX_IMATH_INCLUDE ImathBox.h PATH_SUFFIXES Imath REQUIRED)
set(SOFTGFX_EXR_OPTIONS -isystem ${SOFTGFX_OPENEXR_INCLUDE} -isystem ${SOFTGFX_IMATH_INCLUDE})
set_source_files_properties(src/softgfx/image/exr_io.cpp src/softgfx/image/exr_io_test.cpp src/cmd/cmd_formats_test.cpp
                            PROPERTIES COMPILE_OPTIONS "${SOFTGFX_EXR_OPTIONS}")
endif()

# Warnings and code generation shared by every target of the project.
add_library(softgfx_options INTERFACE)
target_compile_options(softgfx_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough
  $<$<BOOL:${SOFTGFX_WERROR}>:-Werror>
  $<$<BOOL:${SOFTGFX_ARCH}>:-march=${SOFTGFX_ARCH}>
  # No multiply-add contraction: each product and sum rounded as written, as WebAssembly (the
  # playground) rounds them, so both builds print the same digits (docs/playground.md).
  $<$<NOT:$<BOOL:${EMSCRIPTEN}>>:-ffp-contract=off>
  # In a unity build every source is #included into a batch file, so g++ takes a file's anonymous
  # namespace for a header's and warns about each lambda that captures one of its types.
  $<$<AND:$<BOOL:${CMAKE_UNITY_BUILD}>,$<CXX_COMPILER_ID:GNU>>:-Wno-subobject-linkage>)
if(SOFTGFX_SANITIZE)
  target_compile_options(softgfx_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(softgfx_options INTERFACE -fsanitize=address,undefined)
endif()
if(SOFTGFX_FUZZ)
  # Coverage instrumentation for libFuzzer everywhere; the fuzzer's own main is linked into the
  # targets only (fuzz/CMakeLists.txt), so the library and the tool still link normally.
  target_compile_options(softgfx_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(softgfx_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
  # The internal invariants (util/check.h) are checked while fuzzing, whatever the build type.
  target_compile_definitions(softgfx_options INTERFACE SOFTGFX_ENABLE_DCHECK)
endif()

# The library: every stage of the pipeline, one folder each (see README "Architecture").
file(GLOB_RECURSE SOFTGFX_SOURCES CONFIGURE_DEPENDS src/softgfx/*.cpp)
list(FILTER SOFTGFX_SOURCES EXCLUDE REGEX "_test\\.cpp$")
if(SOFTGFX_FUZZ AND NOT SOFTGFX_BUILD_TESTS)
  # A fuzzing build (the `fuzz` preset) makes the fuzz targets only: every parser they test is in
  # the folders up to scene/, which by the include rule need no later folder, so the library is
  # compiled from those folders alone.
  list(FILTER SOFTGFX_SOURCES INCLUDE REGEX "/src/softgfx/(util|math|color|image|raster2d|geometry|scene)/")
endif()
file(GLOB_RECURSE SOFTGFX_HEADERS CONFIGURE_DEPENDS src/softgfx/*.h)
add_library(softgfx STATIC ${SOFTGFX_SOURCES})
add_library(softgfx::softgfx ALIAS softgfx)
target_include_directories(softgfx PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:include>)
target_compile_definitions(softgfx PUBLIC SOFTGFX_VERSION="${PROJECT_VERSION}")
target_link_libraries(softgfx PRIVATE $<BUILD_INTERFACE:softgfx_options> PNG::PNG pugixml::pugixml $<LINK_ONLY:OpenEXR::OpenEXR>
                      $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                      PUBLIC Threads::Threads)

if(SOFTGFX_FUZZ AND NOT SOFTGFX_BUILD_TESTS)
  add_subdirectory(fuzz)
  return()
endif()

# The command-line tool: a thin layer over the library, one file per subcommand.  The subcommands
# form a static library shared by the tool and the tests (which run them in process), so they are
# compiled once.
file(GLOB SOFTGFX_CMD_SOURCES CONFIGURE_DEPENDS src/cmd/*.cpp)
list(FILTER SOFTGFX_CMD_SOURCES EXCLUDE REGEX "_test\\.cpp$")
list(FILTER SOFTGFX_CMD_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(softgfx_cmd STATIC ${SOFTGFX_CMD_SOURCES})
target_include_directories(softgfx_cmd PUBLIC src)
target_link_libraries(softgfx_cmd PUBLIC softgfx CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE softgfx_options)
# render --distribute's processes (src/mpi/): MPI_COMM_WORLD where CMake's FindMPI finds MPI (Open MPI:
# libopenmpi-dev), else a build whose --distribute says it has no MPI.  The MPI communicator is its
# own library, so that MPI's compile flags reach only its file.
# The world is linked into each program rather than into softgfx_cmd, so that a front end that is
# not started by mpirun (the Python module, the playground) takes the world without MPI and keeps
# MPI's shared libraries out of its own.
target_sources(softgfx_cmd PRIVATE src/mpi/without_mpi.cpp)
add_library(softgfx_no_mpi STATIC src/mpi/no_mpi_world.cpp)
target_include_directories(softgfx_no_mpi PRIVATE src)
target_link_libraries(softgfx_no_mpi PRIVATE softgfx_cmd softgfx softgfx_options)  # (fail_without_mpi)
if(SOFTGFX_MPI AND NOT EMSCRIPTEN)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  add_library(softgfx_mpi STATIC src/mpi/mpi_world.cpp)
  target_include_directories(softgfx_mpi PRIVATE src)
  target_link_libraries(softgfx_mpi PRIVATE softgfx softgfx_options MPI::MPI_CXX)
  set(SOFTGFX_PROCESS_WORLD softgfx_mpi)
  message(STATUS "softgfx: render --distribute with MPI (${MPIEXEC_EXECUTABLE})")
else()
  set(SOFTGFX_PROCESS_WORLD softgfx_no_mpi)
  message(STATUS "softgfx: no MPI found; render --distribute reports that it is missing")
endif()
add_executable(softgfx_cli src/cmd/main.cpp)
set_target_properties(softgfx_cli PROPERTIES OUTPUT_NAME softgfx RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(softgfx_cli PRIVATE softgfx_cmd ${SOFTGFX_PROCESS_WORLD} softgfx_options)

if(EMSCRIPTEN)
  # The `wasm` preset builds the playground site only (no tests, no installation).
  add_subdirectory(playground)
  return()
endif()

if(SOFTGFX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE SOFTGFX_TEST_SOURCES CONFIGURE_DEPENDS src/*_test.cpp)
  add_executable(softgfx_tests ${SOFTGFX_TEST_SOURCES})
  # Where a preset compiles as a unity build (debug), the tests are batched too: most of a test
  # file's compile time is the instantiation of the headers it shares with the others (GoogleTest,
  # the JSON library, the CLI), done once per batch instead of once per file. So test files keep
  # their file-local helpers and fixtures under names no other test file uses.
  # The checkout's and the tool's paths reach the tests through a generated header, included by
  # the few tests that read files, rather than as -D flags: a flag holding an absolute path would
  # make every test's compile command differ between checkouts, so none could come from ccache.
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/softgfx_test_paths.h CONTENT
       "#pragma once\n#define SOFTGFX_TEST_BINARY \"$<TARGET_FILE:softgfx_cli>\"\n#define SOFTGFX_SOURCE_DIR \"${CMAKE_CURRENT_SOURCE_DIR}\"\n")
  target_include_directories(softgfx_tests PRIVATE src ${CMAKE_CURRENT_BINARY_DIR}/generated)
  # The subcommands are linked in so that they are tested in process.
  target_link_libraries(softgfx_tests PRIVATE softgfx_cmd ${SOFTGFX_PROCESS_WORLD} softgfx_options GTest::gtest_main $<LINK_ONLY:OpenEXR::OpenEXR>)
  # (The tests are compiled with the library's flags: an inline function of a header compiled at
  # two optimisation levels may round differently, FMAs contracted or not, and the linker keeps
  # one copy for both, so images that must be bit-identical would not be.)
  add_dependencies(softgfx_tests softgfx_cli)
  # The tests' scratch files go to a folder of this build's own (TMPDIR, which
  # std::filesystem::temp_directory_path reads): tests name their folders by test, so two
  # checkouts testing at once would otherwise delete each other's files in /tmp.
  set(SOFTGFX_TEST_TMPDIR ${CMAKE_CURRENT_BINARY_DIR}/test-tmp)
  file(MAKE_DIRECTORY ${SOFTGFX_TEST_TMPDIR})
  gtest_discover_tests(softgfx_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 120 ENVIRONMENT "TMPDIR=${SOFTGFX_TEST_TMPDIR}")

  # One-definition-rule probe: two classes of one name in one namespace (two PixelRects once,
  # closed in raster2d, half-open in raster) make their inline members one symbol, and at -O0,
  # where they are not inlined, the linker keeps whichever object comes first.  This links the
  # raster object before the raster2d one at -O0 and checks a raster2d result that depends on
  # the rectangle's empty().
  add_executable(softgfx_odr_probe cmake/odr_probe.cpp src/softgfx/raster/zbuffer.cpp
                 src/softgfx/raster2d/lines.cpp)
  target_compile_options(softgfx_odr_probe PRIVATE -O0)
  set_target_properties(softgfx_odr_probe PROPERTIES UNITY_BUILD OFF)  # the link order is the point
  target_link_libraries(softgfx_odr_probe PRIVATE softgfx softgfx_options)
  add_test(NAME odr_probe COMMAND softgfx_odr_probe)
  # The general form of that check for types defined in headers: one translation unit that
  # includes every header of the library, where two definitions of one name are a compile error
  # ("redefinition of 'struct softgfx::X'") instead of a silent link-time choice.
  set(all_headers_source "")
  foreach(header IN LISTS SOFTGFX_HEADERS)
    file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR}/src ${header})
    string(APPEND all_headers_source "#include <${rel}>\n")
  endforeach()
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp CONTENT "${all_headers_source}")
  add_library(softgfx_all_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp)
  target_link_libraries(softgfx_all_headers PRIVATE softgfx softgfx_options GTest::gtest)

  # The include rules as tests: every folder includes only the folders before it in the pipeline
  # (README "Architecture"), and the installed headers include no header that is not installed.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME include_layers
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers.py
                     ${CMAKE_CURRENT_SOURCE_DIR}/src)
    # A file that tests SOFTGFX_SIMD_AVX2 without its header silently builds the scalar twin.
    add_test(NAME simd_macro_includes
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_simd_includes.py
                     ${CMAKE_CURRENT_SOURCE_DIR}/src)
    add_test(NAME gltf_reference_reader
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/src/softgfx/geometry/gltf_reference_test.py
                     $<TARGET_FILE:softgfx_cli>)
    # render --distribute under mpirun, byte for byte against one process (docs/distributed.md);
    # not in the sanitizer builds, whose uninstrumented MPI libraries and oversubscribed ranks would
    # only slow it down (the algorithms' tests run there with ranks as threads).
    if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE AND NOT SOFTGFX_SANITIZE AND NOT SOFTGFX_FUZZ)
      include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/distributed_tests.cmake)
    endif()
    add_test(NAME installed_headers
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_installed_headers.py
                     ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR})
  endif()
  # The playground's browser tests (docs/playground.md): they need the `wasm` build, Node.js and
  # Chromium, and the npm packages of playground/tests (npm ci); without them they are skipped.
  find_program(SOFTGFX_NODE node)
  if(SOFTGFX_NODE)
    file(GLOB browser_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/playground/tests/*.test.mjs)
    foreach(t IN LISTS browser_tests)
      get_filename_component(name ${t} NAME_WE)
      add_test(NAME playground_${name} COMMAND ${SOFTGFX_NODE} ${t})
      set_tests_properties(playground_${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL ON
                           ENVIRONMENT "SOFTGFX_NATIVE=$<TARGET_FILE:softgfx_cli>")
    endforeach()
  endif()
endif()

if(SOFTGFX_BUILD_TESTS OR SOFTGFX_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SOFTGFX_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Installation: headers, library and a CMake package so that
#   find_package(softgfx) + target_link_libraries(app softgfx::softgfx) works.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS softgfx EXPORT softgfxTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS softgfx_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Only the public API: a stage's internal headers (SIMD helpers, tile binning, test helpers) sit in
# its detail/ folder, which is not installed, and no installed header includes one (the
# installed_headers test).
install(DIRECTORY src/softgfx DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h"
        PATTERN "detail" EXCLUDE)
install(EXPORT softgfxTargets NAMESPACE softgfx:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/softgfx)
configure_package_config_file(cmake/softgfxConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/softgfxConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/softgfx)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/softgfxConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/softgfxConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/softgfxConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/softgfx)

# The Python module (python/, docs/python.md), when Debian's python3-dev, pybind11-dev and
# python3-numpy are present.
add_subdirectory(python)
