# Benchmarks: programs that print figures (not pass/fail tests). Binaries land in build/bin.
if(NOT DEFINED PARTSCOPE_SHARED_DATA)
  set(PARTSCOPE_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data")
endif()
if(NOT DEFINED PARTSCOPE_CGAL_DATA)
  set(PARTSCOPE_CGAL_DATA "${CMAKE_BINARY_DIR}/cgal-data/data/meshes")
endif()

# partscope_add_bench(NAME SOURCE [LIBS ...]): a benchmark program linked to the core (and LIBS), with the data
# folders it reads by default (PARTSCOPE_SHARED_DATA, PARTSCOPE_CGAL_DATA) and the project's warnings.
function(partscope_add_bench name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE partscope_core ${ARGN})
  target_compile_definitions(${name} PRIVATE PARTSCOPE_SHARED_DATA="${PARTSCOPE_SHARED_DATA}"
                                             PARTSCOPE_CGAL_DATA="${PARTSCOPE_CGAL_DATA}")
  partscope_target_defaults(${name})
endfunction()

# Mesh readers vs OpenMesh's reader on a >= 1M-face mesh (binary PLY and OFF).
partscope_add_bench(partscope-bench-read bench_read.cpp OpenMeshCore)

# partscope-bench-labeling: alpha-expansion / swap, 5 labels, vs CGAL's published Boost BK figures.
partscope_add_bench(partscope-bench-labeling bench_labeling.cpp)

# partscope-bench-sdf: shape diameter function speed vs CGAL's published figure.
partscope_add_bench(partscope-bench-sdf bench_sdf.cpp TBB::tbb)

# partscope-bench-cleanup: removing small pieces of a labeling (the app's Remove small pieces, clean-labels).
partscope_add_bench(partscope-bench-cleanup bench_cleanup.cpp)

# partscope-bench-transfer: labels carried to another tessellation and back (transfer-labels) on labeledDb.
partscope_add_bench(partscope-bench-transfer bench_transfer.cpp)

# partscope-bench-mirror: half of each labeledDb shape's labels mirrored from the other half (mirror-labels).
partscope_add_bench(partscope-bench-mirror bench_mirror.cpp)

# partscope-bench-growth: unlabelled faces filled from the nearest labels (grow-label --fill-unlabelled) on labeledDb.
partscope_add_bench(partscope-bench-growth bench_growth.cpp)

# partscope-bench-segmetrics: the segmentation benchmark's measures for reference segmentations of labeledDb.
partscope_add_bench(partscope-bench-segmetrics bench_segmetrics.cpp)

# partscope-bench-cutpath: cutting a part out along a path through a few clicks, on the ground truth of labeledDb.
partscope_add_bench(partscope-bench-cutpath bench_cutpath.cpp)

# partscope-bench-segments: whole segments labelled with one click (the Segments tool, `segments`) on labeledDb.
partscope_add_bench(partscope-bench-segments bench_segments.cpp)

# partscope-bench-smoothing: Smooth boundary on ragged and shifted ground-truth boundaries of labeledDb.
partscope_add_bench(partscope-bench-smoothing bench_smoothing.cpp)
