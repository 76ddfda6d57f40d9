# The playground: the CLI compiled to WebAssembly (wasm_entry.cpp calls cli::run) and the static
# pages around it, laid out in ${CMAKE_BINARY_DIR}/playground/ (served as it is, offline).
set(site "${CMAKE_BINARY_DIR}/playground")
# The preset compiles as a unity build (CMAKE_UNITY_BUILD), which is what makes the cold build
# short (the debug and fuzz presets build the library that way too, so a clash of two files'
# local helpers shows there first).
add_executable(softgfx_wasm wasm_entry.cpp)
target_link_libraries(softgfx_wasm PRIVATE softgfx_cmd softgfx_no_mpi softgfx_options)
set_target_properties(softgfx_wasm PROPERTIES OUTPUT_NAME softgfx RUNTIME_OUTPUT_DIRECTORY "${site}")
# The in-memory file system at /work, the working folder of every run: the example scenes,
# meshes and SVG files, at the paths the docs use (docs/scenes/..., examples/...).
set(embed
  "SHELL:--embed-file ${PROJECT_SOURCE_DIR}/docs/scenes@/work/docs/scenes"
  "SHELL:--embed-file ${PROJECT_SOURCE_DIR}/examples/meshes@/work/examples/meshes"
  "SHELL:--embed-file ${PROJECT_SOURCE_DIR}/examples/svg@/work/examples/svg")
target_link_options(softgfx_wasm PRIVATE
  -fexceptions
  "SHELL:-s MODULARIZE=1" "SHELL:-s EXPORT_NAME=createSoftgfx" "SHELL:-s ENVIRONMENT=worker,node"
  "SHELL:-s INVOKE_RUN=0" "SHELL:-s EXIT_RUNTIME=0" "SHELL:-s ALLOW_MEMORY_GROWTH=1"
  "SHELL:-s INITIAL_MEMORY=67108864" "SHELL:-s MAXIMUM_MEMORY=2147483648" "SHELL:-s TOTAL_STACK=16777216" "SHELL:-s FORCE_FILESYSTEM=1"
  "SHELL:-s EXPORTED_FUNCTIONS=_softgfx_run,_malloc,_free"
  "SHELL:-s EXPORTED_RUNTIME_METHODS=FS,stringToUTF8,lengthBytesUTF8"
  ${embed})
file(GLOB web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
foreach(f IN LISTS web_files)
  get_filename_component(name ${f} NAME)
  configure_file(${f} "${site}/${name}" COPYONLY)
endforeach()
# The docs the pages link to (docs/NAME.md), with their pictures.
file(GLOB doc_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md ${PROJECT_SOURCE_DIR}/docs/images/*)
foreach(f IN LISTS doc_files)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/docs ${f})
  configure_file(${f} "${site}/docs/${rel}" COPYONLY)
endforeach()
