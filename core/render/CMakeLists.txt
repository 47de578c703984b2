# Pictures people can use: labelled maps (PNG, SVG) and the cycle-closure plot, drawn with QPainter.
# The layout (crop box, label placement, bands, scale bar) is Qt-free and tested on its own.
add_library(slamr_render_layout STATIC
  layout/crop_box.cpp
  layout/label_placement.cpp
  layout/page_layout.cpp
  layout/scale_bar.cpp)
target_link_libraries(slamr_render_layout PUBLIC slamr_types slamr_common PRIVATE slamr_warnings)
slamr_add_gtest(render_layout_test SOURCES layout/layout_test.cpp LIBS slamr_render_layout)

# Qt Gui only (QImage, QPainter, fonts) and Qt Svg's generator: no widgets, works on the offscreen platform.
add_library(slamr_render STATIC
  text_environment.cpp
  picture_output.cpp
  map_scene.cpp
  map_painter.cpp
  map_render.cpp
  path_plot.cpp)
target_link_libraries(slamr_render PUBLIC slamr_render_layout slamr_io Qt6::Gui PRIVATE Qt6::Svg slamr_warnings)

slamr_add_qtest(render_test SOURCES map_render_test.cpp path_plot_test.cpp render_test_main.cpp LIBS slamr_render)
