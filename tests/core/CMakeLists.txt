partscope_add_test(test_mesh SOURCES test_mesh.cpp LABELS core)
partscope_add_test(test_labels SOURCES test_labels.cpp LABELS core io)
partscope_add_test(test_mesh_io SOURCES test_mesh_io.cpp LABELS core io)
partscope_add_test(test_labeling SOURCES test_labeling.cpp LABELS core)
