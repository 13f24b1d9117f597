
# partscope-bench-sdf: shape diameter function speed vs CGAL's published figure.
add_executable(partscope-bench-sdf bench_sdf.cpp)
target_link_libraries(partscope-bench-sdf PRIVATE partscope_core TBB::tbb)
target_compile_definitions(partscope-bench-sdf PRIVATE PARTSCOPE_CGAL_DATA="${CMAKE_BINARY_DIR}/cgal-data/data/meshes")
partscope_target_defaults(partscope-bench-sdf)
