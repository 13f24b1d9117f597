partscope_add_test(test_mesh SOURCES test_mesh.cpp LABELS core)
partscope_add_test(test_labels SOURCES test_labels.cpp LABELS core io)
partscope_add_test(test_mesh_io SOURCES test_mesh_io.cpp LABELS core io)
partscope_add_test(test_labeling SOURCES test_labeling.cpp LABELS core)
partscope_add_test(test_geometry SOURCES test_geometry.cpp LIBS TBB::tbb LABELS core geometry)
set_target_properties(test_geometry PROPERTIES AUTOMOC ON)  # Q_OBJECT test class in the .cpp
partscope_add_test(test_supervised_descriptors SOURCES test_supervised_descriptors.cpp LIBS TBB::tbb LABELS core supervised)
partscope_add_test(test_supervised_pipeline SOURCES test_supervised_pipeline.cpp LIBS TBB::tbb LABELS core supervised)
