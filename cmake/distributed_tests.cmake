# render --distribute under mpirun (included by the top-level CMakeLists.txt when MPI is found):
# every mode with K = 1 … 5 processes against the one-process render, byte for byte, on a scene
# with depth ties and empty tiles (docs/scenes/depth-ties.json), tiles also for the other
# methods, and failing ranks.  Open MPI refuses root without the first two variables (CI runs as
# root); the third keeps shared-memory transfers working in containers that forbid ptrace.
set(distributed_env
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none)
set(distributed_scene ${CMAKE_CURRENT_SOURCE_DIR}/docs/scenes/depth-ties.json)
set(distributed_dir ${CMAKE_CURRENT_BINARY_DIR}/distributed-tests)
function(add_distributed_test name mode ranks)
  add_test(NAME distributed_${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_distributed.sh $<TARGET_FILE:softgfx_cli> ${MPIEXEC_EXECUTABLE}
                   ${mode} ${ranks} ${distributed_scene} ${distributed_dir}/${name} ${ARGN})
  set_tests_properties(distributed_${name} PROPERTIES TIMEOUT 90 ENVIRONMENT "${distributed_env}")
endfunction()
foreach(ranks 1 2 3 4 5)
  add_distributed_test(tiles_${ranks} tiles ${ranks})
  add_distributed_test(depth_${ranks} depth ${ranks})
  add_distributed_test(frames_${ranks} frames ${ranks})
endforeach()
add_distributed_test(tiles_raytrace_3 tiles 3 --method raytrace)
add_distributed_test(tiles_wireframe_2 tiles 2 --method wireframe)
add_distributed_test(tiles_radiosity_2 tiles 2 --method radiosity --patch-size 0.5 --iterations 4)
add_distributed_test(depth_gouraud_noshadows_4 depth 4 --shading gouraud --shadows off)
# Shares that cut through meshes with computed vertex normals, under two shadowing lights
# (docs/scenes/depth-shares.json): each rank prepares only its share and the shadow maps merge
# (K = 1 prepares the whole scene, as depth_1 does already).
foreach(ranks 2 3 4 5)
  add_test(NAME distributed_depth_shares_${ranks}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_distributed.sh $<TARGET_FILE:softgfx_cli> ${MPIEXEC_EXECUTABLE}
                   depth ${ranks} ${CMAKE_CURRENT_SOURCE_DIR}/docs/scenes/depth-shares.json
                   ${distributed_dir}/depth_shares_${ranks} --shading hybrid)
  set_tests_properties(distributed_depth_shares_${ranks} PROPERTIES TIMEOUT 90 ENVIRONMENT "${distributed_env}")
endforeach()
foreach(case missing-scene other-arguments rank-dies killed-mid-run)
  add_test(NAME distributed_fails_${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_distributed_failure.sh $<TARGET_FILE:softgfx_cli>
                   ${MPIEXEC_EXECUTABLE} ${distributed_scene} ${distributed_dir}/fails_${case} ${case})
  set_tests_properties(distributed_fails_${case} PROPERTIES TIMEOUT 90 ENVIRONMENT "${distributed_env}")
endforeach()
# Each rank reads only its share of the scene's mesh files (an OBJ of quads and a binary PLY,
# written by the test): the image and depths against one process, and each rank's
# triangles_loaded about 1/K of the meshes'.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(ranks 2 3)
    add_test(NAME distributed_depth_mesh_files_${ranks}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_distributed_share.py
                     $<TARGET_FILE:softgfx_cli> ${MPIEXEC_EXECUTABLE} ${ranks} ${distributed_dir}/depth_mesh_files_${ranks})
    set_tests_properties(distributed_depth_mesh_files_${ranks} PROPERTIES TIMEOUT 90 ENVIRONMENT "${distributed_env}")
  endforeach()
endif()
