target_sources(partscope_core PRIVATE errors.cpp run_control.cpp atomic_file.cpp hash.cpp png_plot.cpp)
