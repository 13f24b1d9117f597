# Sources of core/descriptors are added here with target_sources(partscope_core PRIVATE ...).
