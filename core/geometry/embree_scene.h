#pragma once
// Internal to core/geometry: the Embree device every query structure shares, and a triangle scene built from a
// Mesh (the ray caster and the closest-point finder both query one). Not part of the public API: only .cpp files
// of core/geometry include it, so no other code sees Embree's headers.
#include <embree3/rtcore.h>

#include "mesh/mesh.h"

namespace partscope::embree {

// One Embree device per process: creating a device costs a few milliseconds and starts Embree's task system, so
// every scene shares it (devices are thread-safe). Never released: it lives as long as the process, like
// Embree's own internal singletons. Throws SolverError when Embree cannot start.
RTCDevice sharedDevice();

// An owned, committed scene of the mesh's triangles (face id = Embree primID, float vertices). A mesh without
// faces gives an empty scene. flags: RTCSceneFlags. Throws SolverError on a device or build error.
class TriangleScene {
 public:
  TriangleScene(const Mesh& mesh, RTCSceneFlags flags);
  ~TriangleScene();
  TriangleScene(const TriangleScene&) = delete;
  TriangleScene& operator=(const TriangleScene&) = delete;
  RTCScene get() const { return m_scene; }

 private:
  RTCScene m_scene = nullptr;
};

// Embree asks applications to run traversal with flush-to-zero and denormals-are-zero set (its kernels slow down
// badly on denormals). The mode is per thread and would leak into the caller's arithmetic on TBB workers, so it
// is set for the duration of one query batch and restored.
class DenormalsOff {
 public:
  DenormalsOff();
  ~DenormalsOff();
  DenormalsOff(const DenormalsOff&) = delete;
  DenormalsOff& operator=(const DenormalsOff&) = delete;

 private:
  unsigned int m_saved = 0;
};

}  // namespace partscope::embree
