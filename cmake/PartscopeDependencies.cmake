# Every third-party dependency is found here, once. The Debian package of each is listed in
# cmake/debian-packages.txt (used by run.sh, test.sh and the README).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)          # dense/sparse linear algebra
find_package(OpenMesh REQUIRED)                        # half-edge TriMesh (targets OpenMeshCore)
find_package(Boost 1.74 REQUIRED)                      # Boost.Graph (header-only parts)
find_package(TBB REQUIRED)                             # parallel loops
find_package(embree 3 REQUIRED)                        # ray casting for the SDF
find_package(nlohmann_json 3 REQUIRED)                 # JSON label files and reports
find_package(TinyGLTF REQUIRED)                        # glTF 2.0 meshes (.gltf, .glb): read, write, export
find_package(ZLIB REQUIRED)                            # PNG plots of the CLI (core/util/png_plot)
find_package(Threads REQUIRED)

if(PARTSCOPE_BUILD_TESTS OR PARTSCOPE_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Core Test)
endif()
if(PARTSCOPE_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets Concurrent)
  find_package(Qt6 QUIET COMPONENTS Charts)
  # Debian's VTK-targets.cmake references MPI::MPI_C (see shared notes).
  find_package(MPI COMPONENTS C)
  if(NOT TARGET MPI::MPI_C)
    add_library(MPI::MPI_C INTERFACE IMPORTED)
  endif()
  # Never GUISupportQt/RenderingQt: Debian builds them against Qt5.
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor RenderingCore
               RenderingOpenGL2 RenderingUI RenderingAnnotation InteractionStyle RenderingFreeType
               IOImage IOGeometry FiltersCore)
endif()
