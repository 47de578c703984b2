# Layers, bottom up: common → {slam, nav, io, eval, devices/protocol, sim} → devices → runtime.
# SLAMR_CORE_DIRS narrows a developer build to some folders; the default builds them all.
set(SLAMR_CORE_DIRS "common;types;slam;nav;io;eval;devices/protocol;devices;sim;runtime" CACHE STRING "core folders to build")
foreach(dir ${SLAMR_CORE_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# The picture renderer (Qt Gui) sits on io; added with it, so build folders configured before it existed get it too.
if("io" IN_LIST SLAMR_CORE_DIRS)
  add_subdirectory(render)
endif()

# The Qt-free core's test support, one library for the layer: the fixtures and fakes in each module's testing/
# folder (io, io/session, slam, nav, devices/protocol; those of slam, nav and protocol are headers). Linked by
# tests and benchmarks only, never by a program (ctest testing_libraries_only_in_tests).
if("io" IN_LIST SLAMR_CORE_DIRS)
  add_library(slamr_core_testing STATIC
    io/testing/test_files.cpp
    io/testing/write_faults.cpp
    io/session/testing/session_test_util.cpp)
  target_link_libraries(slamr_core_testing PUBLIC slamr_session slamr_io slamr_types slamr_common PRIVATE slamr_warnings)
  slamr_test_definitions(slamr_core_testing)  # datasetPath() reads SLAMR_DATASETS_DIR
endif()
