#pragma once
// Evaluation helpers for partial matching (thesis 5.3.1): incomplete copies of real meshes with
// their ground truth carried along, and the correspondence error of eq. 5.4.
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "methods/partial/bilateral.h"

namespace partscope {

// A copy of a mesh with part of it removed.
struct PartialCut {
  Mesh mesh;                    // the kept faces, in their original order, unused vertices dropped
  std::vector<int> keptFaces;   // cut face -> original face
  std::vector<int> vertexMap;   // original vertex -> cut vertex; a removed vertex maps to the kept vertex
                                // nearest along mesh edges (the thesis's rule for landmarks on missing
                                // parts: "the location nearest to the landmark"); -1 = none reachable
  double removedAreaFraction = 0.0;
};

// Removes a geodesic ball: the face farthest (dual-graph geodesics) from a seeded, area-weighted
// random face is the centre (usually an extremity: a limb, a head, a tail), and faces are removed
// by increasing distance from it until `fraction` of the area is gone.
// Pre: fraction in [0, 1), mesh with faces and area. Throws InvalidInput.
PartialCut cutGeodesicBall(const Mesh& mesh, double fraction, std::uint64_t seed = 1);

// Composes vertex maps: result[v] = second[first[v]] (-1 stays -1).
std::vector<int> composeVertexMaps(const std::vector<int>& first, const std::vector<int>& second);

// eq. 5.4 per match (before the sum): the geodesic distance on B, in units of sqrt(area(B)),
// between the matched feature face of B and the ground truth: the nearest face of B incident to
// vertexMapAtoB[first vertex of the feature face of A]. NaN where the ground truth is -1 (or the
// vertex has no face).
// Pre: r computed on (a, b); vertexMapAtoB has a.numVertices() entries in [-1, b.numVertices()).
// Throws InvalidInput.
std::vector<double> matchErrors(const Mesh& a, const Mesh& b, const PartialMatchResult& r,
                                const std::vector<int>& vertexMapAtoB);

}  // namespace partscope
