# slamr_qt_pch(TARGET core|widgets)
# Qt's headers are a large part of a Qt translation unit's compile time: the library targets with many Qt files
# parse the common ones once, into a precompiled header of their own (one precompiled for a target is not valid
# for another whose Qt modules differ). Measured on slamr_workstation_ui's 23 files: 122 CPU-s without, 74 + 10
# for the header with. With SLAMR_QT_PCH=OFF each file parses its own, e.g. to check that it includes what it uses.
option(SLAMR_QT_PCH "Precompile the common Qt headers for the Qt library targets" ON)
function(slamr_qt_pch target kind)
  if(NOT SLAMR_QT_PCH)
    return()
  endif()
  set(headers <QObject> <QString> <QStringList> <QList> <QVariant> <QTimer> <QSettings> <memory> <string> <vector>
              <functional> <optional>)
  if(kind STREQUAL "widgets")
    list(APPEND headers <QWidget> <QMainWindow> <QDialog> <QAction> <QLabel> <QPushButton> <QPainter> <QMenu>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()
