# Sources of core/methods/supervised are added here with target_sources(partscope_core PRIVATE ...).
target_sources(partscope_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/label_context.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stump_boost.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/supervised.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/supervised_eval.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/train_folders.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/correspond.cpp)
