# Benchmarks: programs that print figures (not pass/fail tests). Binaries land in build/bin.
if(NOT DEFINED PARTSCOPE_SHARED_DATA)
  set(PARTSCOPE_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data")
endif()
if(NOT DEFINED PARTSCOPE_CGAL_DATA)
  set(PARTSCOPE_CGAL_DATA "${CMAKE_BINARY_DIR}/cgal-data/data/meshes")
endif()

# Mesh readers vs OpenMesh's reader on a >= 1M-face mesh (binary PLY and OFF).
add_executable(partscope-bench-read bench_read.cpp)
target_link_libraries(partscope-bench-read PRIVATE partscope_core OpenMeshCore)
target_compile_definitions(partscope-bench-read PRIVATE PARTSCOPE_SHARED_DATA="${PARTSCOPE_SHARED_DATA}"
                                                        PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}")
partscope_target_defaults(partscope-bench-read)

# partscope-bench-labeling: alpha-expansion / swap, 5 labels, vs CGAL's published Boost BK figures.
add_executable(partscope-bench-labeling bench_labeling.cpp)
target_link_libraries(partscope-bench-labeling PRIVATE partscope_core)
target_compile_definitions(partscope-bench-labeling PRIVATE PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}")
partscope_target_defaults(partscope-bench-labeling)

# partscope-bench-sdf: shape diameter function speed vs CGAL's published figure.
add_executable(partscope-bench-sdf bench_sdf.cpp)
target_link_libraries(partscope-bench-sdf PRIVATE partscope_core TBB::tbb)
target_compile_definitions(partscope-bench-sdf PRIVATE PARTSCOPE_CGAL_DATA="${CMAKE_BINARY_DIR}/cgal-data/data/meshes")
partscope_target_defaults(partscope-bench-sdf)

# partscope-bench-cleanup: removing small pieces of a labeling (the app's Remove small pieces, clean-labels).
add_executable(partscope-bench-cleanup bench_cleanup.cpp)
target_link_libraries(partscope-bench-cleanup PRIVATE partscope_core)
target_compile_definitions(partscope-bench-cleanup PRIVATE PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}")
partscope_target_defaults(partscope-bench-cleanup)

# partscope-bench-transfer: labels carried to another tessellation and back (transfer-labels) on labeledDb.
add_executable(partscope-bench-transfer bench_transfer.cpp)
target_link_libraries(partscope-bench-transfer PRIVATE partscope_core)
target_compile_definitions(partscope-bench-transfer PRIVATE PARTSCOPE_SHARED_DATA="${PARTSCOPE_SHARED_DATA}"
                                                            PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}")
partscope_target_defaults(partscope-bench-transfer)

# partscope-bench-mirror: half of each labeledDb shape's labels mirrored from the other half (mirror-labels).
add_executable(partscope-bench-mirror bench_mirror.cpp)
target_link_libraries(partscope-bench-mirror PRIVATE partscope_core)
target_compile_definitions(partscope-bench-mirror PRIVATE PARTSCOPE_SHARED_DATA="${PARTSCOPE_SHARED_DATA}"
                                                          PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}")
partscope_target_defaults(partscope-bench-mirror)

# partscope-bench-growth: unlabelled faces filled from the nearest labels (grow-label --fill-unlabelled) on labeledDb.
add_executable(partscope-bench-growth bench_growth.cpp)
target_link_libraries(partscope-bench-growth PRIVATE partscope_core)
target_compile_definitions(partscope-bench-growth PRIVATE PARTSCOPE_SHARED_DATA="${PARTSCOPE_SHARED_DATA}"
                                                          PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}")
partscope_target_defaults(partscope-bench-growth)

# partscope-bench-segmetrics: the segmentation benchmark's measures for reference segmentations of labeledDb.
add_executable(partscope-bench-segmetrics bench_segmetrics.cpp)
target_link_libraries(partscope-bench-segmetrics PRIVATE partscope_core)
target_compile_definitions(partscope-bench-segmetrics PRIVATE PARTSCOPE_SHARED_DATA="${PARTSCOPE_SHARED_DATA}"
                                                              PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}")
partscope_target_defaults(partscope-bench-segmetrics)

# partscope-bench-cutpath: cutting a part out along a path through a few clicks, on the ground truth of labeledDb.
add_executable(partscope-bench-cutpath bench_cutpath.cpp)
target_link_libraries(partscope-bench-cutpath PRIVATE partscope_core)
target_compile_definitions(partscope-bench-cutpath PRIVATE PARTSCOPE_SHARED_DATA="${PARTSCOPE_SHARED_DATA}"
                                                           PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}")
partscope_target_defaults(partscope-bench-cutpath)
