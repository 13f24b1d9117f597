# Sources of core/labeling are added here with target_sources(partscope_core PRIVATE ...).
target_sources(partscope_core PRIVATE graph_labeling.cpp)
