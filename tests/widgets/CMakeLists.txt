# GUI tests: run under xvfb-run -a -s "-screen 0 1280x1024x24" (QT_QPA_PLATFORM=offscreen has no GL here).
partscope_add_test(test_mesh_view SOURCES test_mesh_view.cpp gui_test_support.h GUI LIBS partscope_widgets)
# Picking and rendering at fractional and integer device pixel ratios.
foreach(scale 1.25 1.5 2)
  add_test(NAME test_mesh_view_scale_${scale} COMMAND test_mesh_view)
  set_tests_properties(test_mesh_view_scale_${scale} PROPERTIES LABELS "gui" TIMEOUT 600 RESOURCE_LOCK x_display
                       ENVIRONMENT "QT_SCALE_FACTOR=${scale}")
endforeach()
# The glTF files PartScope writes, read back by VTK's own glTF reader (an independent implementation).
partscope_add_test(test_gltf_vtk SOURCES test_gltf_vtk.cpp LABELS gui io LIBS VTK::IOGeometry VTK::CommonDataModel)
