#pragma once
// The validation report made for every loaded mesh. Hard errors (non-finite coordinates,
// out-of-range indices) are thrown by the readers; this reports everything a mesh may have and
// still be loaded.
#include <string>

#include "mesh/mesh.h"

namespace partscope {

struct MeshReport {
  int vertices = 0;
  int faces = 0;       // triangles
  int polygons = 0;    // file polygons
  int components = 0;  // edge-connected face components
  int boundaryLoops = 0;
  int boundaryEdges = 0;
  int nonManifoldEdges = 0;     // edges shared by more than two faces
  int nonManifoldVertices = 0;  // vertices whose faces form more than one edge-connected fan
  int degenerateFaces = 0;      // zero area (repeated or collinear corners)
  int duplicateFaces = 0;       // faces with the same vertex set as an earlier face
  int unreferencedVertices = 0;
  double totalArea = 0.0;
  double boundingDiagonal = 0.0;
  bool closedManifold() const { return boundaryEdges == 0 && nonManifoldEdges == 0 && nonManifoldVertices == 0; }
};

MeshReport computeMeshReport(const Mesh& mesh);
std::string formatMeshReport(const MeshReport& report);  // human-readable, multi-line

}  // namespace partscope
