# partscope-cli: plain C++ on top of partscope_core (no Qt). Each pipeline adds a cli_<area>.cpp.
add_executable(partscope-cli
  cli/main.cpp
  cli/cli.cpp
  cli/cli_mesh.cpp
  cli/cli_supervised.cpp
)
target_include_directories(partscope-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(partscope-cli PRIVATE partscope_core nlohmann_json::nlohmann_json)
partscope_target_defaults(partscope-cli)

if(PARTSCOPE_BUILD_GUI)
  # The GUI program `partscope` (app/gui/) is added here.
endif()
