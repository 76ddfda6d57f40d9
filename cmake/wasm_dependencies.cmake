# The dependencies of the `wasm` preset (Emscripten): the targets the native build gets from
# find_package, made here from sources.  zlib, libpng and pugixml are compiled from Debian's
# source packages of the versions the native build links (scripts/wasm-sources fetches them), so
# that a PNG written in the browser has the native bytes; CLI11 and nlohmann-json are header-only
# and are copied from Debian's -dev packages into an include folder that holds only them (adding
# /usr/include itself would put the host's C library in front of Emscripten's sysroot).
enable_language(C)
# The compiler cache (the toolchain file hides programs outside Emscripten's root from find_program).
find_program(SOFTGFX_WASM_CCACHE ccache NO_CMAKE_FIND_ROOT_PATH)
if(SOFTGFX_WASM_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SOFTGFX_WASM_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER "${SOFTGFX_WASM_CCACHE}")
endif()

set(SOFTGFX_WASM_SOURCES "$ENV{HOME}/.cache/softgfx/wasm-sources" CACHE PATH
    "Folder of the zlib, libpng1.6 and pugixml sources (scripts/wasm-sources prints it)")
foreach(probe zlib/deflate.c libpng1.6/png.c pugixml/src/pugixml.cpp)
  if(NOT EXISTS "${SOFTGFX_WASM_SOURCES}/${probe}")
    message(FATAL_ERROR "wasm: ${SOFTGFX_WASM_SOURCES}/${probe} is missing; run scripts/bootstrap --wasm")
  endif()
endforeach()

set(dep_include "${CMAKE_BINARY_DIR}/deps-include")
foreach(header_dir CLI nlohmann)
  if(NOT EXISTS "/usr/include/${header_dir}")
    message(FATAL_ERROR "wasm: /usr/include/${header_dir} is missing; run scripts/bootstrap")
  endif()
  file(COPY "/usr/include/${header_dir}" DESTINATION "${dep_include}")
endforeach()

# tinygltf, header-only too (its JSON is nlohmann's, its image decoding is off: geometry/gltf_io.cpp).
file(COPY "/usr/include/tiny_gltf.h" DESTINATION "${dep_include}")

add_library(softgfx_dep_headers INTERFACE)
target_include_directories(softgfx_dep_headers SYSTEM INTERFACE "${dep_include}")
add_library(CLI11::CLI11 ALIAS softgfx_dep_headers)
add_library(nlohmann_json::nlohmann_json ALIAS softgfx_dep_headers)

set(zlib_dir "${SOFTGFX_WASM_SOURCES}/zlib")
add_library(softgfx_zlib STATIC
  ${zlib_dir}/adler32.c ${zlib_dir}/compress.c ${zlib_dir}/crc32.c ${zlib_dir}/deflate.c
  ${zlib_dir}/infback.c ${zlib_dir}/inffast.c ${zlib_dir}/inflate.c ${zlib_dir}/inftrees.c
  ${zlib_dir}/trees.c ${zlib_dir}/uncompr.c ${zlib_dir}/zutil.c)
target_include_directories(softgfx_zlib SYSTEM PUBLIC ${zlib_dir})
target_compile_definitions(softgfx_zlib PRIVATE HAVE_UNISTD_H)

set(png_dir "${SOFTGFX_WASM_SOURCES}/libpng1.6")
configure_file(${png_dir}/scripts/pnglibconf.h.prebuilt "${CMAKE_BINARY_DIR}/png-include/pnglibconf.h" COPYONLY)
add_library(softgfx_png STATIC
  ${png_dir}/png.c ${png_dir}/pngerror.c ${png_dir}/pngget.c ${png_dir}/pngmem.c ${png_dir}/pngpread.c
  ${png_dir}/pngread.c ${png_dir}/pngrio.c ${png_dir}/pngrtran.c ${png_dir}/pngrutil.c ${png_dir}/pngset.c
  ${png_dir}/pngtrans.c ${png_dir}/pngwio.c ${png_dir}/pngwrite.c ${png_dir}/pngwtran.c ${png_dir}/pngwutil.c)
target_include_directories(softgfx_png SYSTEM PUBLIC ${png_dir} "${CMAKE_BINARY_DIR}/png-include")
target_link_libraries(softgfx_png PUBLIC softgfx_zlib)
add_library(PNG::PNG ALIAS softgfx_png)

set(pugi_dir "${SOFTGFX_WASM_SOURCES}/pugixml/src")
add_library(softgfx_pugixml STATIC ${pugi_dir}/pugixml.cpp)
target_include_directories(softgfx_pugixml SYSTEM PUBLIC ${pugi_dir})
add_library(pugixml::pugixml ALIAS softgfx_pugixml)

# No OpenEXR in the page: image/exr_io.cpp, without its headers, says that it cannot write .exr.
add_library(OpenEXR::OpenEXR INTERFACE IMPORTED)

# No threads in the page (a worker without SharedArrayBuffer): the pool runs everything inline.
add_library(softgfx_no_threads INTERFACE)
add_library(Threads::Threads ALIAS softgfx_no_threads)

# The C sources are not written for unity builds (unguarded private headers).
set_target_properties(softgfx_zlib softgfx_png softgfx_pugixml PROPERTIES UNITY_BUILD OFF)
