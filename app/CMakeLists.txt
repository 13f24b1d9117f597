# partscope-cli: plain C++ on top of partscope_core (no Qt). Each pipeline adds a cli_<area>.cpp.
add_executable(partscope-cli
  cli/main.cpp
  cli/cli.cpp
  cli/cli_mesh.cpp
  cli/cli_coseg.cpp
  cli/cli_supervised.cpp
  cli/cli_partial.cpp
)
target_include_directories(partscope-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(partscope-cli PRIVATE partscope_core nlohmann_json::nlohmann_json)
partscope_target_defaults(partscope-cli)


# The programs. The GUI (target `partscope`, sources in app/gui/) needs Qt6 + VTK; a command-line
# program can be added beside it (app/cli/) independently of PARTSCOPE_BUILD_GUI.
if(PARTSCOPE_BUILD_GUI)
  # Everything but main(): linked by the program and by the app tests.
  add_library(partscope_app_gui STATIC
    gui/label_document.h gui/label_document.cpp
    gui/tool_controller.h gui/tool_controller.cpp
    gui/label_palette.h gui/label_palette.cpp
    gui/dataset_model.h gui/dataset_model.cpp
    gui/job_runner.h gui/job_runner.cpp
    gui/main_window.h gui/main_window.cpp gui/main_window_pipelines.cpp gui/main_window_inspect.cpp
    gui/main_window_mirror.cpp
    gui/consensus_dialog.h gui/consensus_dialog.cpp
    gui/main_window_internal.h
    gui/bench.h gui/bench.cpp
    gui/set_overview.h gui/set_overview.cpp
    gui/coseg_sweep_dialog.h gui/coseg_sweep_dialog.cpp
    gui/small_pieces_dialog.h gui/small_pieces_dialog.cpp
    gui/output_folder.h gui/output_folder.cpp)
  set_target_properties(partscope_app_gui PROPERTIES AUTOMOC ON)
  target_include_directories(partscope_app_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
  target_link_libraries(partscope_app_gui PUBLIC partscope_widgets Qt6::Widgets Qt6::Concurrent)
  target_compile_definitions(partscope_app_gui PRIVATE PARTSCOPE_VERSION="${PROJECT_VERSION}")  # Help > About
  partscope_target_defaults(partscope_app_gui)

  add_executable(partscope gui/main.cpp)
  target_compile_definitions(partscope PRIVATE PARTSCOPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(partscope PRIVATE partscope_app_gui)
  partscope_target_defaults(partscope)
endif()
