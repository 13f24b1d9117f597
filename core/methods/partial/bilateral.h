#pragma once
// Bilateral maps for partial matching (thesis chapter 5, van Kaick et al. 2013).
//
// A bilateral map D_(p,q) describes the surface between two feature points p and q (section 5.2):
//  - delta = geodesic distance d(p, q);
//  - initial region: faces whose distance to the shortest path p -> q is < width * delta
//    (width = theta, 0.35 in the thesis);
//  - filtering region: faces with d(p, x) <= delta and d(q, x) <= delta (excludes what lies
//    "behind" p and q);
//  - region of interest = both; its faces are binned by d(p, x) into b equal intervals of
//    [0, delta] (b = 20), each bin sums the face areas, and the vector is divided by its sum.
// The map is directional: D_(p,q) != D_(q,p).
//
// Geodesics follow core/geometry/geodesics.h: Dijkstra on the dual graph of face centroids
// (robust on open, non-manifold and degenerate meshes). Feature points are faces. The path p -> q
// is traced back from q through the neighbour that minimises d(p, y) + w(x, y) (exact on the
// graph); the distance to the path is a Dijkstra from all path faces, stopped at width * delta.
//
// The single-point "geodesic map" of section 5.3.1 (the thesis's baseline) is provided too: 20
// concentric bins of d(p, x) over [0, extent * the longest geodesic of the shape], area summed,
// normalised to sum 1.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

// Descriptors, one per row, each row contiguous (the L1 comparisons walk rows).
using DescriptorRows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct BilateralMapOptions {
  int bins = 20;        // b (thesis: 20); >= 1
  double width = 0.35;  // theta, region offset relative to the path length (thesis: 0.35); > 0
};

// Feature points with their geodesic distance fields.
struct FeatureSet {
  std::vector<int> faces;     // feature points (face ids)
  Eigen::MatrixXd distances;  // faces.size() x numFaces, in units of sqrt(total area); +inf = unreachable
  double unit = 1.0;          // sqrt(total area) of the mesh (distances were divided by it)
};

// A face drawn with probability proportional to its area (inverse CDF of one uniform draw from a
// std::mt19937_64 seeded with `seed`: the same face on every platform). Pre: positive area.
int areaWeightedFace(const Mesh& mesh, std::uint64_t seed);

// Farthest-point sampling on the dual-graph geodesics: the first face is drawn from the seed
// (area-weighted), each next one is the face farthest from those chosen (faces of components
// without a sample count as farthest, so every component gets one as long as count allows).
// Returns min(count, numFaces) distinct faces with their distance fields.
// Pre: mesh with faces and positive area, count >= 1. Throws InvalidInput, Cancelled.
FeatureSet sampleFeaturePoints(const Mesh& mesh, int count, std::uint64_t seed = 1, const RunControl& control = {});

// Distance fields for given feature faces. Throws InvalidInput (face out of range), Cancelled.
FeatureSet featureSetFromFaces(const Mesh& mesh, std::vector<int> faces, const RunControl& control = {});

// The bilateral map of the ordered pair (faces[i], faces[j]) (b values summing to 1), or all
// zeros when the points coincide or lie in different components. If regionOut is given, it
// receives the faces of the region of interest (for display), and binOut the bin (0..b-1) of each.
Eigen::VectorXd bilateralMap(const Mesh& mesh, const FeatureSet& features, int i, int j,
                             const BilateralMapOptions& options = {}, std::vector<int>* regionOut = nullptr,
                             std::vector<int>* binOut = nullptr);

// All ordered pairs: row i * n + j holds D_(i,j) (n = features); rows with i == j are zero.
// Threading: parallel over pairs (TBB); the result does not depend on the thread count.
DescriptorRows bilateralMaps(const Mesh& mesh, const FeatureSet& features, const BilateralMapOptions& options = {},
                              const RunControl& control = {});

// Single-point geodesic maps, one row per feature: bins over [0, extent * L] with L the longest
// finite feature distance of the shape; area fractions summing to 1. extent in (0, 1].
DescriptorRows geodesicMaps(const Mesh& mesh, const FeatureSet& features, double extent, int bins = 20);

// Correspondence between two shapes with the thesis's two-step scheme (section 5.3.1).
struct PartialMatchOptions {
  enum class Descriptor { Bilateral, GeodesicMap };
  Descriptor descriptor = Descriptor::Bilateral;
  BilateralMapOptions map;
  double geodesicExtent = 1.0;  // GeodesicMap: extent as a fraction of the longest geodesic; (0, 1]
  int features = 50;            // feature points per shape (thesis: 50); >= 3
  double alpha = 0.7;           // eq. 5.3 weight of the geodesic inconsistency (thesis: 0.7); >= 0
  double keepFraction = 0.7;    // matches kept per filtering pass (thesis: top 70%); (0, 1]
  int filterPasses = 2;         // thesis: twice; >= 0
  std::uint64_t seed = 1;       // feature sampling
};

struct PointMatch {
  int featureA = 0, featureB = 0;  // indices into featuresA / featuresB
  int faceA = 0, faceB = 0;        // the feature faces
  int votes = 0;                   // votes of step 1 (GeodesicMap: 0)
  double consistency = 0.0;        // normalised eq. 5.3 cost at the last filtering pass (lower = better)
};

struct PartialMatchResult {
  FeatureSet featuresA, featuresB;
  std::vector<PointMatch> candidates;  // step 1: one per feature of A that got a match
  std::vector<PointMatch> matches;     // after the filtering passes of eq. 5.3
  double descriptorSeconds = 0.0, matchSeconds = 0.0;
};

// Pre: options in range, meshes with faces and positive area. Throws InvalidInput, Cancelled.
// Deterministic for a seed, independent of the thread count.
PartialMatchResult matchPartial(const Mesh& a, const Mesh& b, const PartialMatchOptions& options = {},
                                const RunControl& control = {});
// The same on given feature sets (e.g. for several descriptors on the same points).
PartialMatchResult matchPartial(const Mesh& a, FeatureSet fa, const Mesh& b, FeatureSet fb,
                                const PartialMatchOptions& options = {}, const RunControl& control = {});

// For display: per face, the index (into `features`) of the nearest of the given feature points
// within `radius` (units sqrt(total area)), or -1. Ties go to the lower index.
// Pre: features indices valid for fs. Throws InvalidInput.
std::vector<int> featurePatches(const Mesh& mesh, const FeatureSet& fs, const std::vector<int>& features, double radius);

// Retrieval (section 5.3.2): a shape's signature is the set of its bilateral maps over all
// ordered pairs of `features` feature points (thesis: 20 -> 380 maps), and eq. 5.5 compares two
// signatures: sum over f1 of min_f2 |f1 - f2|_1 plus the same the other way.
struct ShapeSignature {
  DescriptorRows maps;  // one descriptor per row (rows of coincident/unreachable pairs dropped)
};
ShapeSignature bilateralSignature(const Mesh& mesh, int features = 20, const BilateralMapOptions& options = {},
                                  std::uint64_t seed = 1, const RunControl& control = {});
ShapeSignature geodesicMapSignature(const Mesh& mesh, int features = 20, double extent = 1.0, int bins = 20,
                                    std::uint64_t seed = 1, const RunControl& control = {});
// eq. 5.5. Empty signatures give +inf. Threading: serial (call in parallel over pairs).
double signatureDistance(const ShapeSignature& a, const ShapeSignature& b);

}  // namespace partscope
