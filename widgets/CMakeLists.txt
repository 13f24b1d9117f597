# partscope_widgets: reusable Qt6 + VTK widgets, no application state.
add_library(partscope_widgets STATIC vtk_viewport.h vtk_viewport.cpp mesh_view.h mesh_view.cpp)
set_target_properties(partscope_widgets PROPERTIES AUTOMOC ON)
target_include_directories(partscope_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(partscope_widgets PUBLIC partscope_core Qt6::Widgets Qt6::OpenGLWidgets ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS partscope_widgets MODULES ${VTK_LIBRARIES})
partscope_target_defaults(partscope_widgets)
