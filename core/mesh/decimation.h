#pragma once
// Level-of-detail proxy of a mesh by vertex clustering [Rossignac and Borrel 1993]: vertices are
// snapped to a uniform grid, each occupied cell becomes one vertex (the mean of its vertices), and
// a face survives when its three vertices fall in three different cells (duplicates of the same
// cell triple are dropped). Fast (linear, no priority queue) and robust on any input (non-manifold,
// several components, degenerate faces), which is what a viewer needs while the camera moves.
// Quality is that of clustering, not of quadric edge collapse: fine for a moving preview, not for
// analysis.
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct ClusterDecimation {
  Mesh mesh;                    // the proxy
  std::vector<int> sourceFace;  // per proxy face: the first input face (in file order) it stands for
  int gridResolution = 0;       // cells along the longest bounding-box side
};

// Aims at about targetFaces faces (within a factor ~1.5; the grid is refined or coarsened at most
// 6 times). Returns the input itself (sourceFace = identity) when it has <= targetFaces faces.
// Pre: targetFaces >= 4. Throws InvalidInput, Cancelled. Threading: serial; pure.
ClusterDecimation decimateByVertexClustering(const Mesh& mesh, int targetFaces, const RunControl& control = {});

}  // namespace partscope
