partscope_add_test(test_mesh SOURCES test_mesh.cpp LABELS core)
partscope_add_test(test_labels SOURCES test_labels.cpp LABELS core io)
partscope_add_test(test_mesh_io SOURCES test_mesh_io.cpp LABELS core io)
partscope_add_test(test_io_formats SOURCES test_io_formats.cpp LABELS core io)
set_target_properties(test_io_formats PROPERTIES AUTOMOC ON)  # the test includes its .moc

# Debian's libcgal-demo ships varied real meshes (non-manifold, holes, polygons) in a tarball;
# unpack only data/meshes into the build folder once, at configure time. test_datasets skips
# with a message when the package is not installed.
set(PARTSCOPE_CGAL_TARBALL "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH "libcgal-demo data tarball")
if(EXISTS "${PARTSCOPE_CGAL_TARBALL}" AND NOT IS_DIRECTORY "${CMAKE_BINARY_DIR}/cgal-data/data/meshes")
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/cgal-data")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${PARTSCOPE_CGAL_TARBALL}" data/meshes
                  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}/cgal-data" RESULT_VARIABLE _cgal_untar)
  if(NOT _cgal_untar EQUAL 0)
    message(WARNING "could not unpack ${PARTSCOPE_CGAL_TARBALL} (${_cgal_untar}); test_datasets will skip CGAL meshes")
  endif()
endif()
partscope_add_test(test_datasets SOURCES test_datasets.cpp LABELS core io data)
set_target_properties(test_datasets PROPERTIES AUTOMOC ON)

partscope_add_test(test_labeling SOURCES test_labeling.cpp LABELS core)
partscope_add_test(test_gentle_boost SOURCES test_gentle_boost.cpp LABELS core)

partscope_add_test(test_geometry SOURCES test_geometry.cpp LIBS TBB::tbb LABELS core geometry)
set_target_properties(test_geometry PROPERTIES AUTOMOC ON)  # Q_OBJECT test class in the .cpp
partscope_add_test(test_selection SOURCES test_selection.cpp LABELS core)
partscope_add_test(test_functional_map SOURCES test_functional_map.cpp LABELS core geometry)
set_target_properties(test_functional_map PROPERTIES AUTOMOC ON)  # the test includes its .moc
partscope_add_test(test_boundary_smoothing SOURCES test_boundary_smoothing.cpp LABELS core)
partscope_add_test(test_label_cleanup SOURCES test_label_cleanup.cpp LABELS core)
set_target_properties(test_label_cleanup PROPERTIES AUTOMOC ON)
partscope_add_test(test_label_growth SOURCES test_label_growth.cpp LABELS core)
set_target_properties(test_label_growth PROPERTIES AUTOMOC ON)
partscope_add_test(test_cut_path SOURCES test_cut_path.cpp LABELS core)
set_target_properties(test_cut_path PROPERTIES AUTOMOC ON)
partscope_add_test(test_vertex_labels SOURCES test_vertex_labels.cpp LABELS core io)
set_target_properties(test_vertex_labels PROPERTIES AUTOMOC ON)
partscope_add_test(test_point_labels SOURCES test_point_labels.cpp LABELS core io)
set_target_properties(test_point_labels PROPERTIES AUTOMOC ON)
partscope_add_test(test_part_import SOURCES test_part_import.cpp LABELS core io)
set_target_properties(test_part_import PROPERTIES AUTOMOC ON)
partscope_add_test(test_label_vocabulary SOURCES test_label_vocabulary.cpp LABELS core io)
# Co-segmentation (coseg helper).
foreach(t test_coseg_learning test_coseg_eval test_coseg_descriptors test_coseg_pipeline)
  partscope_add_test(${t} SOURCES ${t}.cpp LABELS core coseg)
  set_target_properties(${t} PROPERTIES AUTOMOC ON)
endforeach()
partscope_add_test(test_supervised_descriptors SOURCES test_supervised_descriptors.cpp LIBS TBB::tbb LABELS core supervised)
partscope_add_test(test_supervised_pipeline SOURCES test_supervised_pipeline.cpp LIBS TBB::tbb LABELS core supervised)

partscope_add_test(test_png_plot SOURCES test_png_plot.cpp LIBS ZLIB::ZLIB LABELS core)
set_target_properties(test_png_plot PROPERTIES AUTOMOC ON)
partscope_add_test(test_decimation SOURCES test_decimation.cpp LABELS core)
set_target_properties(test_decimation PROPERTIES AUTOMOC ON)
# Bilateral maps (thesis chapter 5).
partscope_add_test(test_partial SOURCES test_partial.cpp LABELS core partial)
set_target_properties(test_partial PROPERTIES AUTOMOC ON)
partscope_add_test(test_gltf SOURCES test_gltf.cpp LABELS core io)
set_target_properties(test_gltf PROPERTIES AUTOMOC ON)
partscope_add_test(test_mirror SOURCES test_mirror.cpp LIBS TBB::tbb LABELS core geometry)
set_target_properties(test_mirror PROPERTIES AUTOMOC ON)
partscope_add_test(test_label_transfer SOURCES test_label_transfer.cpp LIBS TBB::tbb LABELS core geometry)
set_target_properties(test_label_transfer PROPERTIES AUTOMOC ON)
target_include_directories(test_label_transfer PRIVATE ${CMAKE_SOURCE_DIR}/bench)  # subdivideMidpoints
partscope_add_test(test_label_consensus SOURCES test_label_consensus.cpp LABELS core)
set_target_properties(test_label_consensus PROPERTIES AUTOMOC ON)
partscope_add_test(test_segmentation_metrics SOURCES test_segmentation_metrics.cpp LABELS core)
set_target_properties(test_segmentation_metrics PROPERTIES AUTOMOC ON)
partscope_add_test(test_shape_segments SOURCES test_shape_segments.cpp LABELS core)
set_target_properties(test_shape_segments PROPERTIES AUTOMOC ON)
