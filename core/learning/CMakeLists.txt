# Sources of core/learning are added here with target_sources(partscope_core PRIVATE ...).
target_sources(partscope_core PRIVATE gentle_boost.cpp)
