target_sources(partscope_mesh PRIVATE label_vocabulary.cpp)  # palette files of the app (own line: fewer merge conflicts)
target_sources(partscope_mesh PRIVATE label_cleanup.cpp)  # small pieces of a labeling (app, CLI)
target_sources(partscope_mesh PRIVATE label_growth.cpp)  # grow / shrink a label, fill unlabelled faces (app, CLI)
target_sources(partscope_mesh PRIVATE vertex_labels.cpp)  # per-vertex label files (app, CLI)
target_sources(partscope_mesh PRIVATE point_labels.cpp)  # labelled point clouds (app, CLI)
target_sources(partscope_mesh PRIVATE part_import.cpp)  # shapes annotated as part meshes: PartNet (app, CLI)
target_sources(partscope_mesh PRIVATE io_gltf.cpp)  # glTF 2.0 meshes through tinygltf (read, write, export)
target_link_libraries(partscope_mesh PRIVATE TinyGLTF::TinyGLTF)
target_sources(partscope_mesh PRIVATE mesh.cpp mesh_io.cpp io_off.cpp io_obj.cpp io_ply.cpp io_stl.cpp
                                      labels.cpp validation.cpp shape_set.cpp export.cpp selection.cpp
                                      decimation.cpp)
target_sources(partscope_mesh PRIVATE cut_path.cpp)  # cutting a part along a path drawn on the surface (app, CLI)
# Needs the graph-cut solver of labeling/, so it belongs to the full library.
target_sources(partscope_core PRIVATE boundary_smoothing.cpp)
