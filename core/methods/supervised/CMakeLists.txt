# Sources of core/methods/supervised are added here with target_sources(partscope_core PRIVATE ...).
