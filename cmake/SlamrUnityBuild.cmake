# CI builds every tree as a unity build (.ci/bootstrap passes -DCMAKE_UNITY_BUILD=ON): one compiler run per batch
# of a target's files parses the shared headers (GoogleTest, Qt, Eigen) once instead of once per file, which cuts
# the build's CPU time about in half (protocol_test's nine files: 43 CPU-s alone, 19 in one batch). A developer's
# build stays file by file, so an edit recompiles one file.
#
# The files below define file-local names (in anonymous namespaces) that clash with a neighbour's in the same batch,
# so they are compiled on their own. A new clash shows as a "redefinition" or "ambiguous" error in a unity build
# only: rename the local helper, or add its file here.
set(SLAMR_UNITY_ALONE
  core/devices/protocol/p2os_config.cpp
  core/io/tag_csv.cpp
  core/io/testing/write_faults_test.cpp
  core/nav/distance_field.cpp
  core/nav/frontiers_test.cpp
  core/nav/navigator_test.cpp
  core/nav/tag_goal_test.cpp
  core/render/path_plot.cpp
  core/sim/diff_drive_robot_test.cpp
  core/sim/drive_script.cpp
  core/sim/next_day.cpp
  core/sim/noise_profile_test.cpp
  core/sim/urg_model_test.cpp
  core/slam/slam_r_estimator_pruning_test.cpp
  core/render/path_plot_test.cpp
  tests/sim_end_to_end_test.cpp
  core/runtime/slam_worker_test.cpp
)
# Targets whose files nearly all share local names (each `slamr` command has its own `fail`): file by file.
set(SLAMR_UNITY_ALONE_TARGETS slamr_cli)

# A source property is seen only in the folder that sets it: set it in the file's folder and in every folder above
# it that has its own CMakeLists.txt, the root included (a target may list files of a subfolder).
function(slamr_unity_alone)
  foreach(target ${SLAMR_UNITY_ALONE_TARGETS})
    if(TARGET ${target})
      set_target_properties(${target} PROPERTIES UNITY_BUILD OFF)
    endif()
  endforeach()
  foreach(file ${SLAMR_UNITY_ALONE})
    if(NOT EXISTS ${CMAKE_SOURCE_DIR}/${file})
      message(FATAL_ERROR "SlamrUnityBuild.cmake lists ${file}, which does not exist")
    endif()
    string(REGEX REPLACE "/.*" "" top ${file})
    if(NOT top STREQUAL "core" AND NOT top IN_LIST SLAMR_TOP_DIRS)
      continue()  # a folder this tree does not build (the sanitizer presets leave out bench/ and fuzz/)
    endif()
    get_filename_component(dir ${CMAKE_SOURCE_DIR}/${file} DIRECTORY)
    while(TRUE)
      if(EXISTS ${dir}/CMakeLists.txt)
        set_source_files_properties(${CMAKE_SOURCE_DIR}/${file} DIRECTORY ${dir}
                                    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
      endif()
      if(dir STREQUAL CMAKE_SOURCE_DIR)
        break()
      endif()
      get_filename_component(dir ${dir} DIRECTORY)
    endwhile()
  endforeach()
endfunction()
