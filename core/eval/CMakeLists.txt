# Sources of core/eval are added here with target_sources(partscope_core PRIVATE ...).
target_sources(partscope_core PRIVATE labeling_accuracy.cpp)
