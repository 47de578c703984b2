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
