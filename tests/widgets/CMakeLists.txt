# The GUI: pipeline (no display), widgets and the `lidarbench` smoke test (under Xvfb).
if(NOT TARGET lidarbench_widgets)
  return()
endif()
lb_add_qt_test(NAME test_widgets_pipeline SOURCES test_widgets_pipeline.cpp widget_test_util.h LABELS widgets)
lb_add_qt_test(NAME test_widgets_gui SOURCES test_widgets_gui.cpp widget_test_util.h LABELS widgets
               LIBRARIES lidarbench_widgets XVFB)
# Desktop conventions: shortcuts, About, menu order, preferences, drag and drop, load progress, high DPI.
lb_add_qt_test(NAME test_widgets_desktop SOURCES test_widgets_desktop.cpp widget_test_util.h LABELS widgets
               LIBRARIES lidarbench_widgets XVFB)
target_compile_definitions(test_widgets_desktop PRIVATE QT_NO_KEYWORDS)
# The Tune dock: a sweep in the background, applying a point (undoable), cancel, presets.
lb_add_qt_test(NAME test_widgets_tune SOURCES test_widgets_tune.cpp widget_test_util.h LABELS widgets
               LIBRARIES lidarbench_widgets XVFB)
target_compile_definitions(test_widgets_tune PRIVATE QT_NO_KEYWORDS)
lb_add_qt_test(NAME test_widgets_smoke SOURCES test_widgets_smoke.cpp widget_test_util.h LABELS widgets XVFB)
# The tests use the built-in plugins and the executables.
foreach(t test_widgets_pipeline test_widgets_gui test_widgets_smoke test_widgets_desktop test_widgets_tune)
  add_dependencies(${t} lbplugin_ground_z_threshold lbplugin_ground_plane_ransac)
endforeach()
add_dependencies(test_widgets_smoke lidarbench)
