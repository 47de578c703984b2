# Widgets: the GUI building blocks. They receive immutable snapshots; they never own workers.
add_library(slamr_widgets
  view_transform.cpp
  grid_tile_cache.cpp
  map_canvas.cpp
  map_canvas_paint.cpp
  map_canvas_navigation.cpp
  time_text.cpp
  tag_csv.cpp
  tag_commands.cpp
  tag_table_model.cpp
  tag_canvas_controller.cpp
  log_console.cpp
  qt_message_forwarder.cpp
  teleop_pad.cpp
  device_panel.cpp
  link_indicator.cpp
  device_detection_panel.cpp
  replay_bar.cpp
  tag_panel.cpp)
set_target_properties(slamr_widgets PROPERTIES AUTOMOC ON)
slamr_qt_pch(slamr_widgets widgets)
target_link_libraries(slamr_widgets PUBLIC Qt6::Widgets Qt6::SerialPort slamr_runtime slamr_io PRIVATE slamr_warnings)

slamr_add_qtest(view_transform_test SOURCES view_transform_test.cpp LIBS slamr_widgets)
slamr_add_qtest(grid_tile_cache_test SOURCES grid_tile_cache_test.cpp LIBS slamr_widgets)
slamr_add_qtest(map_canvas_test SOURCES map_canvas_test.cpp LIBS slamr_widgets)
slamr_add_qtest(tag_table_model_test SOURCES tag_table_model_test.cpp LIBS slamr_widgets)
slamr_add_qtest(time_text_test SOURCES time_text_test.cpp LIBS slamr_widgets)
slamr_add_qtest(tag_csv_test SOURCES tag_csv_test.cpp LIBS slamr_widgets)
slamr_add_qtest(teleop_pad_test SOURCES teleop_pad_test.cpp LIBS slamr_widgets)
slamr_add_qtest(replay_bar_test SOURCES replay_bar_test.cpp LIBS slamr_widgets)
slamr_add_qtest(device_panel_test SOURCES device_panel_test.cpp LIBS slamr_widgets)
slamr_add_qtest(device_detection_panel_test SOURCES device_detection_panel_test.cpp LIBS slamr_widgets)
slamr_add_qtest(log_console_test SOURCES log_console_test.cpp LIBS slamr_widgets)
slamr_add_qtest(qt_message_forwarder_test SOURCES qt_message_forwarder_test.cpp LIBS slamr_widgets)
slamr_add_qtest(tag_panel_test SOURCES tag_panel_test.cpp LIBS slamr_widgets)
