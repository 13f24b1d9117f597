#pragma once
// Geodesic distances on a mesh. Policy: distances are computed on the graph of face centroids
// (dual graph, edge weight = centroid-to-shared-edge-midpoint-to-centroid length) with Dijkstra:
// robust on non-manifold, open and degenerate meshes. Faces unreachable from every source (other
// connected components) get +infinity, never 0.
#include <Eigen/Core>
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

// Distances from a set of source faces (multi-source) to every face. Throws InvalidInput for a
// source id out of range, Cancelled.
Eigen::VectorXd faceGeodesicDistances(const Mesh& mesh, const std::vector<int>& sourceFaces,
                                      const RunControl& control = {});

}  // namespace partscope
