partscope_add_test(test_cli_mesh SOURCES test_cli_mesh.cpp LABELS cli)
add_dependencies(test_cli_mesh partscope-cli)
