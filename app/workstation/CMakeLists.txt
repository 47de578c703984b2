# slamr-workstation: the desktop GUI. main.cpp only wires; behaviour lives in widgets/ and controllers.
add_library(slamr_workstation_ui STATIC
  workstation_app.cpp
  main_window.cpp
  status_bar_controller.cpp
  replay_controller.cpp
  preferences.cpp
  preferences_dialog.cpp
  device_controller.cpp
  device_detection.cpp
  sim_launcher.cpp
  world_tags.cpp
  language.cpp
  export_jobs.cpp
  export_controller.cpp
  closure_source.cpp
  closure_result_dialog.cpp
  closure_text.cpp
  evaluate_controller.cpp
  session_recorder.cpp
  session_prompts.cpp
  session_controller.cpp
  rebuild_stream.cpp
  recent_files.cpp
  session_menu.cpp
  app_icon.cpp
  command_line.cpp
  navigation_controller.cpp
  navigation_worker.cpp
  navigation_text.cpp
  navigation_ui.cpp)
set_target_properties(slamr_workstation_ui PROPERTIES AUTOMOC ON)
slamr_qt_pch(slamr_workstation_ui widgets)
# The window icon, the same SVG the package installs into the icon theme.
set(slamr_icon_svg ${PROJECT_SOURCE_DIR}/packaging/org.slamr.workstation.svg)
set_source_files_properties(${slamr_icon_svg} PROPERTIES QT_RESOURCE_ALIAS org.slamr.workstation.svg)
qt_add_resources(slamr_workstation_ui slamr_icons PREFIX /icons FILES ${slamr_icon_svg})
target_link_libraries(slamr_workstation_ui PUBLIC slamr_widgets slamr_runtime slamr_nav slamr_slam slamr_io slamr_render slamr_session slamr_devices slamr_sim_world PRIVATE slamr_warnings)
# Evaluate ▸ Cycle-closure test reuses `slamr closure`'s job.
target_link_libraries(slamr_workstation_ui PUBLIC slamr_cli)

add_executable(slamr-workstation main.cpp)
target_link_libraries(slamr-workstation PRIVATE slamr_workstation_ui slamr_version slamr_warnings)
if(SLAMR_TSAN_QT_SHIM)  # a TSan build of the workstation runs on the same uninstrumented Qt
  target_link_libraries(slamr-workstation PRIVATE slamr_tsan_qt_shim)
endif()

# Translations: lupdate reads the app's, the widgets' and the device drivers' sources; the .qm files are embedded under :/i18n.
file(GLOB slamr_translated_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h
  ${PROJECT_SOURCE_DIR}/core/devices/*.cpp  # the drivers' log lines
  ${PROJECT_SOURCE_DIR}/core/types/slam_option_table.cpp  # the SLAM options' labels and module titles
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(FILTER slamr_translated_sources EXCLUDE REGEX "_test\\.cpp$")
qt_add_translations(slamr-workstation
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/slamr_en.ts ${PROJECT_SOURCE_DIR}/translations/slamr_es.ts
  SOURCES ${slamr_translated_sources}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  LUPDATE_OPTIONS -no-obsolete -locations none -tr-function-alias QT_TRANSLATE_NOOP+=SLAMR_TRANSLATE_NOOP)

# The workstation's test support (testing/): a Workstation without a window for the session tests, synthetic
# CARMEN logs, the navigation tests' rooms. Linked by tests and benchmarks only, never by a program.
add_library(slamr_workstation_testing STATIC testing/session_test_support.cpp testing/synthetic_log_test_util.cpp)
target_link_libraries(slamr_workstation_testing PUBLIC slamr_workstation_ui slamr_core_testing
                      PRIVATE slamr_warnings)

slamr_add_gtest(rebuild_stream_test SOURCES rebuild_stream_test.cpp rebuild_stream.cpp LIBS slamr_session)
slamr_add_qtest(language_test SOURCES language_test.cpp language.cpp LIBS Qt6::Core)
slamr_add_qtest(status_bar_controller_test SOURCES status_bar_controller_test.cpp LIBS slamr_workstation_ui)
slamr_add_qtest(main_window_test SOURCES main_window_test.cpp LIBS slamr_workstation_testing)
slamr_add_qtest(export_controller_test SOURCES export_controller_test.cpp LIBS slamr_workstation_testing)
# Reads the Spanish catalogue lrelease made for the workstation, and the .ts it came from.
slamr_add_qtest(translation_test SOURCES translation_test.cpp LIBS slamr_workstation_ui)
target_compile_definitions(translation_test PRIVATE SLAMR_QM_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(translation_test slamr-workstation_lrelease)
slamr_add_qtest(evaluate_controller_test SOURCES evaluate_controller_test.cpp LIBS slamr_workstation_testing)
slamr_add_qtest(preferences_test SOURCES preferences_test.cpp LIBS slamr_workstation_ui)
slamr_add_qtest(preferences_dialog_test SOURCES preferences_dialog_test.cpp LIBS slamr_workstation_ui)
slamr_add_qtest(replay_controller_test SOURCES replay_controller_test.cpp LIBS slamr_workstation_testing)
slamr_add_qtest(workstation_app_test SOURCES workstation_app_test.cpp LIBS slamr_workstation_testing)
slamr_add_qtest(relocalisation_flow_test SOURCES relocalisation_flow_test.cpp LIBS slamr_workstation_testing)

# End to end against `slamr sim` (found beside this folder as ../slamr/slamr, like the application does).
slamr_add_qtest(device_controller_test SOURCES device_controller_test.cpp LIBS slamr_workstation_ui)
slamr_add_qtest(device_status_sim_test SOURCES device_status_sim_test.cpp LIBS slamr_workstation_ui slamr_sim_emulators)
if(TARGET slamr)
  add_dependencies(device_controller_test slamr)
endif()

# Sessions: save → reopen identical, unsaved-changes prompts, and recovery of a helper process killed
# with SIGKILL while it records (the helper is the Workstation the window uses, without the window; a test
# program, so it lives with the test support).
add_executable(session_record_helper testing/session_record_helper.cpp)
target_link_libraries(session_record_helper PRIVATE slamr_workstation_testing slamr_warnings)
slamr_mark_test_only(session_record_helper)
if(SLAMR_TSAN_QT_SHIM)  # a Qt test process too (see cmake/SlamrTsanQtShim.cmake)
  target_link_libraries(session_record_helper PRIVATE slamr_tsan_qt_shim)
endif()
slamr_add_qtest(session_controller_test SOURCES session_controller_test.cpp LIBS slamr_workstation_testing)
target_compile_definitions(session_controller_test PRIVATE SLAMR_SESSION_HELPER="$<TARGET_FILE:session_record_helper>")
add_dependencies(session_controller_test session_record_helper)
# SIGKILL at seeded moments during Save As (issue 7), through the same helper.
slamr_add_qtest(session_save_kill_test SOURCES session_save_kill_test.cpp LIBS slamr_workstation_testing)
target_compile_definitions(session_save_kill_test PRIVATE SLAMR_SESSION_HELPER="$<TARGET_FILE:session_record_helper>")
add_dependencies(session_save_kill_test session_record_helper)

# --help and --version without a display (issue 19): answered before the QApplication exists.
add_test(NAME workstation_no_display
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_display_test.sh $<TARGET_FILE:slamr-workstation> ${PROJECT_VERSION})

# Navigation (issue 17): the worker (its scans' age) and the controller on synthetic rooms, the window's menus and
# keys, and end to end on `slamr sim` (a tag goal after the mapping lap).
slamr_add_qtest(navigation_worker_test SOURCES navigation_worker_test.cpp LIBS slamr_workstation_ui)
slamr_add_qtest(navigation_controller_test SOURCES navigation_controller_test.cpp LIBS slamr_workstation_ui)
slamr_add_qtest(navigation_ui_test SOURCES navigation_ui_test.cpp LIBS slamr_workstation_ui)
slamr_add_qtest(navigation_sim_test SOURCES navigation_sim_test.cpp LIBS slamr_workstation_ui)
if(TARGET slamr)
  add_dependencies(navigation_sim_test slamr)
endif()
