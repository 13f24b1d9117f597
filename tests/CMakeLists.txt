# QtTest executables run by CTest. partscope_add_test(name SOURCES ... [LIBS ...] [LABELS ...] [GUI])
# GUI tests run under xvfb-run (see test.sh); the environment variable PARTSCOPE_SHARED_DATA
# points at ../shared/data (tests skip with a message when it is absent).
set(PARTSCOPE_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "The shared test data folder")
set(PARTSCOPE_CGAL_DATA "${CMAKE_BINARY_DIR}/cgal-data/data/meshes" CACHE PATH "Unpacked CGAL demo meshes")

# Builds every test labelled "core", and every app and view test with the programs they run (the
# sanitizer builds of .ci/sanitizers.sh).
add_custom_target(core-tests)
add_custom_target(gui-tests)

function(partscope_add_test name)
  cmake_parse_arguments(T "GUI" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE partscope_core Qt6::Core Qt6::Test ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    PARTSCOPE_SHARED_DATA="${PARTSCOPE_SHARED_DATA}"
    PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}"
    PARTSCOPE_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
    PARTSCOPE_EXAMPLES="${CMAKE_SOURCE_DIR}/examples"
    PARTSCOPE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  partscope_target_defaults(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set(labels ${T_LABELS})
  if(T_GUI)
    list(APPEND labels gui)
    # GUI tests share one X display under xvfb-run: run them one at a time, or a window of one
    # test steals activation from another and window shortcuts stop firing.
    set_tests_properties(${name} PROPERTIES RESOURCE_LOCK x_display)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT})
  if("core" IN_LIST labels)
    add_dependencies(core-tests ${name})
  endif()
  if("app" IN_LIST labels OR "gui" IN_LIST labels)
    add_dependencies(gui-tests ${name})
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(cli)
if(PARTSCOPE_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(app)
  add_dependencies(gui-tests partscope partscope-cli)  # the window's tests run both programs
endif()
