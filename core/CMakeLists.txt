# partscope_mesh: the mesh model, its file formats, label files and vocabularies, and the utilities
# (errors, atomic files, hashing, progress and cancel). No geometry processing. A library of its own
# so that the parser fuzzers (fuzz/) compile only this: the fuzz build of all of core took 264 s of
# the 1473 s of ./test.sh on 2 cores.
add_library(partscope_mesh STATIC)
target_include_directories(partscope_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(partscope_mesh
  PUBLIC Eigen3::Eigen OpenMeshCore Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE ZLIB::ZLIB)
target_compile_definitions(partscope_mesh PUBLIC _USE_MATH_DEFINES)
partscope_target_defaults(partscope_mesh)

# partscope_core: the library. No Qt, no VTK. Each folder adds its own sources.
add_library(partscope_core STATIC)
target_include_directories(partscope_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(partscope_core
  PUBLIC partscope_mesh Eigen3::Eigen OpenMeshCore Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb embree ZLIB::ZLIB)
target_compile_definitions(partscope_core PUBLIC _USE_MATH_DEFINES)
partscope_target_defaults(partscope_core)

foreach(dir util mesh geometry descriptors learning labeling eval methods/coseg methods/supervised methods/partial)
  add_subdirectory(${dir})
endforeach()
