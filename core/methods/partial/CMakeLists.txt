# Sources of core/methods/partial are added here with target_sources(partscope_core PRIVATE ...).
