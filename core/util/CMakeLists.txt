target_sources(partscope_mesh PRIVATE errors.cpp run_control.cpp atomic_file.cpp hash.cpp png_plot.cpp sampling.cpp)
