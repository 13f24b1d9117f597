# The skeleton registers these before their sources exist (the io helper adds them); register each
# only when present so the tree configures meanwhile.
foreach(t test_mesh test_labels test_mesh_io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
    partscope_add_test(${t} SOURCES ${t}.cpp LABELS core io)
  endif()
endforeach()
partscope_add_test(test_selection SOURCES test_selection.cpp LABELS core)
