partscope_add_test(test_mesh SOURCES test_mesh.cpp LABELS core)
partscope_add_test(test_labels SOURCES test_labels.cpp LABELS core io)
partscope_add_test(test_mesh_io SOURCES test_mesh_io.cpp LABELS core io)
partscope_add_test(test_geometry SOURCES test_geometry.cpp LIBS TBB::tbb LABELS core geometry)
set_target_properties(test_geometry PROPERTIES AUTOMOC ON)  # Q_OBJECT test class in the .cpp
