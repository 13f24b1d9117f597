# partscope_core: the library. No Qt, no VTK. Each folder adds its own sources.
add_library(partscope_core STATIC)
target_include_directories(partscope_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(partscope_core
  PUBLIC Eigen3::Eigen OpenMeshCore Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb embree ZLIB::ZLIB)
target_compile_definitions(partscope_core PUBLIC _USE_MATH_DEFINES)
partscope_target_defaults(partscope_core)

foreach(dir util mesh geometry descriptors learning labeling eval methods/coseg methods/supervised methods/partial)
  add_subdirectory(${dir})
endforeach()
