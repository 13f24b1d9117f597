# Sources of core/geometry are added here with target_sources(partscope_core PRIVATE ...).
