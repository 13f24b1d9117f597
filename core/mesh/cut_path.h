#pragma once
// Cutting a part along a path drawn on the surface ("intelligent scissors" for meshes, after Funkhouser et al.,
// Modeling by example, 2004): the user clicks a few points on or near the boundary a part should have, the path
// runs along mesh edges from click to click, each leg the cheapest, where an edge costs its length times a factor
// that is small on concave creases, so the path snaps to the valleys between parts (the minima rule, Hoffman and
// Richards 1984) instead of cutting straight across a part. The faces on one side of the path, up to it and to the
// labels around the clicked face, then take a label: a closed loop cuts out a region, an open path drawn across a
// label from one of its boundaries to another splits that label.
//
// Edge factor: exp(-concavity * theta / pi) for a concave edge of dihedral angle theta (between the two face
// normals), 1 for a flat, convex, boundary or non-manifold edge. concavity = 0 is the shortest path along the edges.
// The default was chosen on the dev half of the labeledDb classes and measured on the other half (docs/RESULTS.md,
// "Cutting along a path").
#include <span>
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct CutPathOptions {
  double concavity = 2.0;  // >= 0 and finite: how strongly the path prefers concave creases (chosen: see above)
};

// The vertex graph of a mesh with the cut costs, built once per mesh and options (a 1M-face mesh takes a fraction of
// a second), then queried per click. Threading: the queries are const and safe from any thread.
class CutGraph {
 public:
  // Throws InvalidInput (options).
  explicit CutGraph(const Mesh& mesh, const CutPathOptions& options = {});

  int numVertices() const { return static_cast<int>(m_offsets.size()) - 1; }
  // The cheapest path along edges from `from` to `to`, its vertices in order (from first, to last; one vertex when
  // they are equal), or empty when `to` is in another component. Ties go to the smaller vertex id, so the path does
  // not depend on the order edges are stored in.
  // Throws InvalidInput (a vertex out of range), Cancelled.
  std::vector<int> path(int from, int to, const RunControl& control = {}) const;
  // The cost of the edge a-b (its length times its factor); infinity when there is no such edge.
  double edgeCost(int a, int b) const;

 private:
  std::vector<int> m_offsets;   // CSR: neighbours of vertex v are m_targets[m_offsets[v] .. m_offsets[v+1])
  std::vector<int> m_targets;   // sorted per vertex
  std::vector<double> m_costs;  // per entry
};

// The path through the waypoints in order (vertex ids): the legs of CutGraph::path joined, and with `closed` the leg
// from the last back to the first, so the result ends where it starts. Consecutive equal waypoints are one.
// Throws InvalidInput (fewer than 2 distinct waypoints, fewer than 3 for a closed path, a vertex out of range, a
// waypoint another component holds: the message names the two), Cancelled.
std::vector<int> cutPathThrough(const CutGraph& graph, std::span<const int> waypoints, bool closed,
                                const RunControl& control = {});

// The faces reached from seedFace across shared edges that are not edges of the path (consecutive vertices of
// pathVertices), through faces with the seed's label only when faceLabels is given (empty: every face), sorted. A
// closed path around a part gives the faces of its side; an open path across a label, from one of its boundaries to
// another, gives the faces of the label on the seed's side. A path that does not separate gives the whole region.
// Pre: faceLabels empty or of size numFaces. Throws InvalidInput (seed or a path vertex out of range, sizes).
// Threading: safe from any thread on a const mesh.
std::vector<int> facesInsideCut(const Mesh& mesh, std::span<const int> pathVertices, int seedFace,
                                std::span<const int> faceLabels = {});

}  // namespace partscope
