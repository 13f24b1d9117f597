partscope_add_test(test_mesh SOURCES test_mesh.cpp LABELS core)
partscope_add_test(test_labels SOURCES test_labels.cpp LABELS core io)
partscope_add_test(test_mesh_io SOURCES test_mesh_io.cpp LABELS core io)
partscope_add_test(test_labeling SOURCES test_labeling.cpp LABELS core)
# Co-segmentation (coseg helper).
foreach(t test_coseg_learning test_coseg_eval test_coseg_descriptors test_coseg_pipeline)
  partscope_add_test(${t} SOURCES ${t}.cpp LABELS core coseg)
  set_target_properties(${t} PROPERTIES AUTOMOC ON)
endforeach()
partscope_add_test(test_geometry SOURCES test_geometry.cpp LIBS TBB::tbb LABELS core geometry)
set_target_properties(test_geometry PROPERTIES AUTOMOC ON)  # Q_OBJECT test class in the .cpp
