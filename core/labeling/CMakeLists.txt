# Sources of core/labeling are added here with target_sources(partscope_core PRIVATE ...).
