#pragma once
// Face selection routines used by the annotation tools: angle-bounded region growing, connected
// components, geodesic disks on the dual graph, and projection of faces into a screen region.
// All of them are iterative (explicit queues / heaps, no recursion) so a 1M-face region cannot
// overflow the stack, and all return face ids sorted ascending.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace partscope {

struct AngleFillOptions {
  double maxDihedral =
      30.0 * 3.14159265358979323846 / 180.0;  // radians, [0, pi]; edges sharper than this stop the fill
  bool stopAtLabels = true;                   // do not cross into faces whose label differs from the seed face's label
  int maxFaces = -1;                          // stop after this many faces (-1 = no limit)
};

// Grows a region from seed across shared edges whose dihedral angle (angle between the two face
// normals, FaceAdjacency::dihedral) is <= maxDihedral; with stopAtLabels, only through faces that
// carry the seed's label. The "sharp edge" fill annotators ask for (default 30 degrees).
// Pre: 0 <= seed < numFaces; faceLabels empty or of size numFaces.
// Throws InvalidInput (seed out of range, label size mismatch, maxDihedral outside [0, pi]).
// Threading: safe from any thread on a const mesh.
std::vector<int> angleBoundedFill(const Mesh& mesh, int seed, std::span<const int> faceLabels,
                                  const AngleFillOptions& options = {});

// The edge-connected component containing seed; with sameLabelOnly (and faceLabels given), only
// faces reachable through faces with the seed's label (a "segment").
// Pre/Throws: as angleBoundedFill. Threading: safe from any thread on a const mesh.
std::vector<int> connectedComponentFaces(const Mesh& mesh, int seed, std::span<const int> faceLabels = {},
                                         bool sameLabelOnly = false);

// Faces whose centroid lies within geodesic distance radius of the seed face's centroid, with the
// distance approximated by Dijkstra over the dual graph (edge length = centroid-to-centroid
// distance). Biased high (never below Euclidean distance; up to ~1.6x on a regular triangulated
// grid, the zig-zag through centroids), robust on any mesh, and cannot jump across gaps.
// Pre: 0 <= seed < numFaces, radius >= 0. Throws InvalidInput. Threading: safe on a const mesh.
std::vector<int> geodesicDisk(const Mesh& mesh, int seed, double radius);

// A screen region in display pixels, origin top-left, y down (widget device pixels).
struct ScreenRegion {
  enum class Kind { Disk, Rectangle, Polygon };
  Kind kind = Kind::Disk;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();   // Disk: centre, pixels
  double radius = 0.0;                                // Disk: radius, pixels (compared un-squared)
  Eigen::Vector2d corner0 = Eigen::Vector2d::Zero();  // Rectangle: any two opposite corners
  Eigen::Vector2d corner1 = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> polygon;  // Polygon (lasso): closed implicitly, even-odd rule
  bool contains(const Eigen::Vector2d& p) const;
};

// Faces whose projected centroid falls inside region, regardless of occlusion ("paint through").
// worldToClip maps homogeneous world points to clip space (projection * view); width/height are
// the viewport in pixels. Faces behind the eye (clip w <= 0) are never selected; with
// frontFacingOnly, faces whose normal points away from eye (a world point) are skipped.
// Pre: width, height > 0. Throws InvalidInput. Threading: safe on a const mesh.
std::vector<int> facesInScreenRegion(const Mesh& mesh, const Eigen::Matrix4d& worldToClip, int width, int height,
                                     const ScreenRegion& region, bool frontFacingOnly = false,
                                     const Eigen::Vector3d& eye = Eigen::Vector3d::Zero());

// Even-odd point-in-polygon test (lasso). Polygon closed implicitly; fewer than 3 points: false.
bool pointInPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace partscope
