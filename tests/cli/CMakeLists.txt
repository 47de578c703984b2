# End-to-end tests of the slamr binary. The real-data test slices ../shared/datasets at run time into the
# build folder (nothing is copied into the repository) and skips with a message when the data is absent.
if(TARGET slamr)
  add_test(NAME cli_map_real_slice
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/map_real_slice.sh $<TARGET_FILE:slamr> ${SLAMR_DATASETS_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/map_real_slice)
  set_tests_properties(cli_map_real_slice PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME cli_bad_input
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:slamr> ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
  # slamr navigate (issue 17): a tag reached without contact; an unknown tag or world refused.
  add_test(NAME cli_navigate
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/navigate.sh $<TARGET_FILE:slamr> ${CMAKE_CURRENT_BINARY_DIR}/navigate)
  add_test(NAME cli_navigate_ptys
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/navigate_ptys.sh $<TARGET_FILE:slamr> ${CMAKE_CURRENT_BINARY_DIR}/navigate_ptys)
  # Full disk and read-only output folder (issue 7).
  add_test(NAME cli_write_faults
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/write_faults.sh $<TARGET_FILE:slamr> ${CMAKE_CURRENT_BINARY_DIR}/write_faults)
endif()
