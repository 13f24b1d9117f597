# Application tests. GUI ones run under xvfb-run -a -s "-screen 0 1280x1024x24".
foreach(t test_label_document test_dataset_model test_job_runner)
  partscope_add_test(${t} SOURCES ${t}.cpp LIBS partscope_app_gui LABELS app)
  target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/widgets)
endforeach()
partscope_add_test(test_tools SOURCES test_tools.cpp GUI LIBS partscope_app_gui LABELS app)
target_include_directories(test_tools PRIVATE ${CMAKE_SOURCE_DIR}/tests/widgets)
foreach(scale 1.25 1.5 2)
  add_test(NAME test_tools_scale_${scale} COMMAND test_tools)
  set_tests_properties(test_tools_scale_${scale} PROPERTIES LABELS "app;gui" TIMEOUT 600 RESOURCE_LOCK x_display
                       ENVIRONMENT "QT_SCALE_FACTOR=${scale}")
endforeach()
# Main window: settings, Help menu, label vocabulary, job cancel; the crash-recovery test runs the real program.
partscope_add_test(test_main_window SOURCES test_main_window.cpp GUI LIBS partscope_app_gui LABELS app)
target_include_directories(test_main_window PRIVATE ${CMAKE_SOURCE_DIR}/tests/widgets)
partscope_add_test(test_crash_recovery SOURCES test_crash_recovery.cpp GUI LABELS app)
target_compile_definitions(test_crash_recovery PRIVATE PARTSCOPE_GUI_EXE="$<TARGET_FILE:partscope>")
add_dependencies(test_crash_recovery partscope)
# View > Set overview and partscope --contact-sheet (the program is run too).
partscope_add_test(test_set_overview SOURCES test_set_overview.cpp GUI LIBS partscope_app_gui LABELS app)
target_include_directories(test_set_overview PRIVATE ${CMAKE_SOURCE_DIR}/tests/widgets)
target_compile_definitions(test_set_overview PRIVATE PARTSCOPE_GUI_EXE="$<TARGET_FILE:partscope>")
add_dependencies(test_set_overview partscope)
