# Sources of core/geometry are added here with target_sources(partscope_core PRIVATE ...).
target_sources(partscope_core PRIVATE
  embree_scene.cpp
  closest_point.cpp
  label_transfer.cpp
  mirror.cpp
  ray_caster.cpp
  shape_diameter.cpp
  geodesics.cpp
  laplacian.cpp
  functional_map.cpp
  upright.cpp
  coalign.cpp
  view_direction.cpp)
