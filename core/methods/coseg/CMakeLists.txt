# Sources of core/methods/coseg are added here with target_sources(partscope_core PRIVATE ...).
target_sources(partscope_core PRIVATE coseg.cpp coseg_output.cpp coseg_segments.cpp shape_segments.cpp)
