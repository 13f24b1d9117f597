partscope_add_test(test_cli_mesh SOURCES test_cli_mesh.cpp LABELS cli)
add_dependencies(test_cli_mesh partscope-cli)

partscope_add_test(test_cli_coseg SOURCES test_cli_coseg.cpp LABELS cli)
add_dependencies(test_cli_coseg partscope-cli)
set_target_properties(test_cli_coseg PROPERTIES AUTOMOC ON)  # Q_OBJECT test class in the .cpp (main sets this in partscope_add_test)

partscope_add_test(test_cli_supervised SOURCES test_cli_supervised.cpp LABELS cli)
add_dependencies(test_cli_supervised partscope-cli)

partscope_add_test(test_cli_partial SOURCES test_cli_partial.cpp LABELS cli)
add_dependencies(test_cli_partial partscope-cli)
set_target_properties(test_cli_partial PROPERTIES AUTOMOC ON)
