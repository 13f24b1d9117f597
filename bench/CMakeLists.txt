
add_executable(partscope-bench-labeling bench_labeling.cpp)
target_link_libraries(partscope-bench-labeling PRIVATE partscope_core)
partscope_target_defaults(partscope-bench-labeling)
