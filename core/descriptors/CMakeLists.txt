# Sources of core/descriptors are added here with target_sources(partscope_core PRIVATE ...).
target_sources(partscope_core PRIVATE coseg_descriptors.cpp)
target_sources(partscope_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/face_descriptors.cpp)
