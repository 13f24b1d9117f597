# Sources of core/eval are added here with target_sources(partscope_core PRIVATE ...).
target_sources(partscope_core PRIVATE labeling_accuracy.cpp label_comparison.cpp label_consensus.cpp result_folder.cpp
  segmentation_metrics.cpp)
target_sources(partscope_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/correspondence_accuracy.cpp)
