# The ThreadSanitizer happens-before shim for an uninstrumented Qt (tests/support/tsan_qt_shim.cpp):
# linked into the Qt test executables only when the build uses -fsanitize=thread; the Release and ASan
# builds never see it. docs/hardening.md says what it models and why that is sound.
set(slamr_tsan_build OFF)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=([a-z,]*,)?thread")
  set(slamr_tsan_build ON)
endif()
option(SLAMR_TSAN_QT_SHIM "Link the TSan happens-before shim for Qt into the Qt tests" ${slamr_tsan_build})
if(SLAMR_TSAN_QT_SHIM AND NOT slamr_tsan_build)
  message(FATAL_ERROR "SLAMR_TSAN_QT_SHIM needs -fsanitize=thread in CMAKE_CXX_FLAGS")
endif()
if(SLAMR_TSAN_QT_SHIM)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
  # An object library: its definitions must take part in the link (an archive member would never be
  # pulled in, since libQt6Core already defines every symbol it interposes).
  add_library(slamr_tsan_qt_shim OBJECT ${PROJECT_SOURCE_DIR}/tests/support/tsan_qt_shim.cpp
                                       ${PROJECT_SOURCE_DIR}/tests/support/tsan_qt_shim_dtor.cpp)
  target_link_libraries(slamr_tsan_qt_shim PUBLIC Qt6::Core ${CMAKE_DL_LIBS} PRIVATE slamr_warnings)
  # Qt Gui hands image conversions to Core's thread pool and joins them with a QSemaphore: export these
  # from the executable so those cross-library calls reach the shim (calls inside Core never do).
  foreach(sym _ZN9QRunnable6createESt8functionIFvvEE _ZN11QThreadPool5startESt8functionIFvvEEi
              _ZN10QSemaphore7releaseEi _ZN10QSemaphore7acquireEi _ZN10QSemaphore10tryAcquireEi
              _ZN10QSemaphore10tryAcquireEii)
    target_link_options(slamr_tsan_qt_shim INTERFACE "LINKER:--export-dynamic-symbol=${sym}")
  endforeach()
endif()
