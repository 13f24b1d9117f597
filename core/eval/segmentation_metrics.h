#pragma once
// The mesh segmentation benchmark's measures [Chen, Golovinskiy, Funkhouser 2009, "A Benchmark for 3D Mesh
// Segmentation"], which compare two segmentations of one mesh as partitions, with no matching of labels:
// Cut Discrepancy (where the boundaries are), Hamming Distance, Rand Index and the Global / Local Consistency
// Errors [Martin et al. 2001] (how the regions overlap). Lower is better for every one of them; 0 when the two
// segmentations are the same partition. Also the mean IoU of today's part-segmentation papers (ShapeNet part,
// PartNet), which needs labels matched to the reference's (meanPartIou). Used by `partscope-cli compare`,
// `eval labels` and the app's Tools > Compare with labels.
//
// Conventions, chosen here and measured in docs/RESULTS.md ("The segmentation benchmark's measures"):
// - Every measure is area-weighted: a region's size is its area, and the Rand Index is the probability that
//   two random surface points are treated differently (same segment in one, different in the other). So a
//   measure does not change when a mesh is refined. (Chen et al. allow face counts or areas.)
// - Faces the reference leaves unlabelled are left out of every measure (they are where the truth says
//   nothing); faces `segments` leaves unlabelled form one segment of their own (SegmentUnit::Labels) or one per
//   piece (Pieces), so leaving faces unlabelled is never free.
// - A segment is a label (all its faces, even in several pieces: four legs labelled "leg" are one region), or,
//   with SegmentUnit::Pieces, each edge-connected piece of a label, the unit of the benchmark's own
//   segmentations.
// - Cut Discrepancy: a cut is the set of mesh edges between two compared faces of different segments (mesh
//   boundaries are no cuts). DCD(A => B) is the mean, over the points of A's cut (every edge by its length), of
//   the distance along the mesh's edges (Dijkstra on the vertex graph, vertexGeodesicDistances) to the nearest
//   point of B's cut, interpolated linearly along each edge between its two ends (exact for a cut parallel to
//   another along grid lines; walking the edge to an end instead would put such a cut a quarter edge too far). CD =
//   (DCD(S => R) + DCD(R => S)) / avgRadius, avgRadius = the area-weighted mean distance of the surface from its area
//   centroid, as in the paper's equation. (The benchmark's released code divides the sum of both directions' distances
//   by the number of points of both cuts instead; both directional means are reported, so either can be formed.)
//   Undefined (NaN) when exactly one of the two has no cut, 0 when neither has; cut points that no point of the other
//   cut can reach (another connected component) are left out of the mean and their length reported.
#include <vector>

#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

enum class SegmentUnit {
  Labels,  // a segment is every face of one label
  Pieces,  // a segment is one edge-connected piece of one label
};

struct SegmentationMetricsOptions {
  SegmentUnit unit = SegmentUnit::Labels;
  bool cutDiscrepancy = true;  // the only measure that needs more than the overlap of the regions (two Dijkstras)
};

struct SegmentationMetrics {
  int segments = 0;           // segments of `segments` on the compared faces
  int referenceSegments = 0;  // segments of the reference
  double comparedArea = 0.0;  // area of the faces the reference labels
  // Chen et al.'s Hamming Distance with the reference as the truth: missing rate Rm = sum over reference regions
  // of their area outside the segment that covers most of them, / compared area; false alarm rate Rf = the same
  // with the roles swapped; distance = (Rm + Rf) / 2. In [0, 1).
  double hammingMissing = 0.0;
  double hammingFalseAlarm = 0.0;
  double hammingDistance = 0.0;
  double randIndexError = 0.0;          // 1 - Rand Index, in [0, 1]
  double globalConsistencyError = 0.0;  // GCE, in [0, 1): one direction of refinement for the whole surface
  double localConsistencyError = 0.0;   // LCE <= GCE: the direction may change from point to point
  // Cut Discrepancy (NaN when undefined, or when options.cutDiscrepancy is off) and its two directional means,
  // both in units of avgRadius.
  double cutDiscrepancy = 0.0;
  double cutDistanceToReference = 0.0;    // DCD(segments => reference) / avgRadius
  double cutDistanceFromReference = 0.0;  // DCD(reference => segments) / avgRadius
  double cutLength = 0.0;                 // length of the cut of `segments`
  double referenceCutLength = 0.0;        // length of the reference's cut
  double unreachableCutLength = 0.0;      // cut length of either side with no point of the other cut reachable
};

// segments, reference: per face, a label id >= 0 or kUnlabelled (-1); any ids (they are not matched).
// Pre: both of size mesh.numFaces(). Throws InvalidInput (sizes, ids below -1), Cancelled. Deterministic.
// Threading: safe from any thread on a const mesh.
SegmentationMetrics compareSegmentations(const Mesh& mesh, const std::vector<int>& segments,
                                         const std::vector<int>& reference,
                                         const SegmentationMetricsOptions& options = {},
                                         const RunControl& control = {});

// The means of the measures over several comparisons (the shapes of a set): every field is the mean over all of
// them, except the cut discrepancy and its two directions, which are the means over the comparisons where the cut
// discrepancy is defined (NaN when it is nowhere); *withCut (if given) receives how many those are. The counts,
// areas and lengths are means too. Empty: every field 0 and the cut discrepancy NaN. Pure.
SegmentationMetrics meanSegmentationMetrics(const std::vector<SegmentationMetrics>& metrics, int* withCut = nullptr);

// The mean IoU of a labeling against a reference in the reference's label ids, with each label l of `labels` taken
// as the part labelToPart[l] (-1 = none: compareLabelings's labelToReference, or a set's matching, as
// labelingAccuracy takes it; empty: the ids are the parts'), as the ShapeNet part benchmark computes it per
// shape [Qi et al. 2017]: IoU(k) = |label k in both| / |label k in either| (area-weighted), averaged over the
// numParts parts of the vocabulary; a part neither gives IoU 1. Faces of `labels` with -1 or an id >= numParts
// (an unmatched label) are in no part. A face the reference leaves unlabelled is in no reference part, but a
// label that claims it widens that label's union (as compare's per-part IoU counts it). Pre: sizes agree, numParts
// >= 1, every label id below labelToPart's size when it is given. Throws InvalidInput. Pure.
double meanPartIou(const Eigen::VectorXd& faceAreas, const std::vector<int>& labels, const std::vector<int>& reference,
                   int numParts, const std::vector<int>& labelToPart = {});

}  // namespace partscope
