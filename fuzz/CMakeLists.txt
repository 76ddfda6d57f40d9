# Fuzz targets (docs/fuzzing.md).  One source per parser, each defining LLVMFuzzerTestOneInput:
#  - with SOFTGFX_FUZZ (the `fuzz` preset, clang): fuzz_NAME, a libFuzzer binary;
#  - with the tests: softgfx_fuzz_replay, every target linked to a plain main that feeds it the
#    files of corpus/NAME and regressions/NAME, one ctest test per target, so every build
#    replays the seeds and every crash input found so far.
set(SOFTGFX_FUZZ_TARGETS transform obj obj_share mtl ply ply_share scene svg png ppm pfm spectrum stl off gltf)

if(SOFTGFX_FUZZ)
  foreach(name IN LISTS SOFTGFX_FUZZ_TARGETS)
    add_executable(fuzz_${name} ${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE softgfx softgfx_options)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
endif()

if(SOFTGFX_BUILD_TESTS)
  set(replay_sources replay_main.cpp)
  foreach(name IN LISTS SOFTGFX_FUZZ_TARGETS)
    # A copy of the source per target, so that each renames the entry point in its own TU.
    set(copy ${CMAKE_CURRENT_BINARY_DIR}/replay_${name}.cpp)
    file(GENERATE OUTPUT ${copy} CONTENT
         "#define LLVMFuzzerTestOneInput fuzz_entry_${name}\n#include \"${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp\"\n")
    list(APPEND replay_sources ${copy})
  endforeach()
  add_executable(softgfx_fuzz_replay ${replay_sources})
  set_target_properties(softgfx_fuzz_replay PROPERTIES UNITY_BUILD OFF)  # each file renames the entry point
  target_include_directories(softgfx_fuzz_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(softgfx_fuzz_replay PRIVATE softgfx softgfx_options)
  foreach(name IN LISTS SOFTGFX_FUZZ_TARGETS)
    add_test(NAME fuzz_replay.${name}
             COMMAND softgfx_fuzz_replay ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 120)
  endforeach()
endif()
