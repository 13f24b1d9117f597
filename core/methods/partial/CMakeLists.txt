# Bilateral maps for partial matching (thesis chapter 5).
target_sources(partscope_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/bilateral.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/partial_eval.cpp)
