# The Qt-free simulator: world, ray casting, sensor and robot models, drive scripts, the runner.
# The shipped worlds and drive scripts are compiled in (embed_resources.cmake) so binaries are self-contained.
set(SLAMR_SIM_RESOURCES_DIR "${PROJECT_SOURCE_DIR}/resources")
file(GLOB SLAMR_SIM_RESOURCE_FILES CONFIGURE_DEPENDS
     RELATIVE "${SLAMR_SIM_RESOURCES_DIR}"
     "${SLAMR_SIM_RESOURCES_DIR}/worlds/*.world" "${SLAMR_SIM_RESOURCES_DIR}/drives/*.drive")
list(SORT SLAMR_SIM_RESOURCE_FILES)
list(TRANSFORM SLAMR_SIM_RESOURCE_FILES PREPEND "${SLAMR_SIM_RESOURCES_DIR}/" OUTPUT_VARIABLE SLAMR_SIM_RESOURCE_PATHS)
set(SLAMR_SIM_EMBEDDED_CPP "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_resources.cpp")
add_custom_command(
  OUTPUT "${SLAMR_SIM_EMBEDDED_CPP}"
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${SLAMR_SIM_EMBEDDED_CPP}" "-DROOT=${SLAMR_SIM_RESOURCES_DIR}"
          "-DFILES=${SLAMR_SIM_RESOURCE_FILES}" -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_resources.cmake"
  DEPENDS ${SLAMR_SIM_RESOURCE_PATHS} "${CMAKE_CURRENT_SOURCE_DIR}/embed_resources.cmake"
  COMMENT "Embedding shipped worlds and drive scripts"
  VERBATIM)

add_library(slamr_sim_world STATIC
  sim_text.cpp
  world.cpp
  world_parser.cpp
  world_writer.cpp
  world_geometry.cpp
  world_catalog.cpp
  urg_model.cpp
  id12_model.cpp
  diff_drive_robot.cpp
  drive_script.cpp
  drive_follower.cpp
  sim_world_runner.cpp
  sim_recording.cpp
  noise_profile.cpp
  floor_outline.cpp
  generated_layout.cpp
  generated_names.cpp
  object_placer.cpp
  world_validator.cpp
  world_generator.cpp
  next_day.cpp
  true_grid.cpp
  "${SLAMR_SIM_EMBEDDED_CPP}")
target_link_libraries(slamr_sim_world PUBLIC slamr_types slamr_common PRIVATE slamr_warnings)

slamr_add_gtest(sim_world_test
  SOURCES
    sim_text_test.cpp
    world_parser_test.cpp
    world_writer_test.cpp
    world_geometry_test.cpp
    urg_model_test.cpp
    id12_model_test.cpp
    diff_drive_robot_test.cpp
    drive_script_test.cpp
    drive_follower_test.cpp
    sim_world_runner_test.cpp
    object_move_test.cpp
    shipped_worlds_test.cpp
    noise_profile_test.cpp
    true_grid_test.cpp
  LIBS slamr_sim_world)
slamr_add_gtest(sim_generator_test SOURCES world_generator_test.cpp world_validator_test.cpp next_day_test.cpp
                LIBS slamr_sim_world)
add_subdirectory(emulators)
