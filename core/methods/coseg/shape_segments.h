#pragma once
// Candidate segments of one shape on its own, for labelling a whole segment with one click (the app's
// Segments tool, `partscope-cli segments`): stage 1 and 2 of the co-segmentation (thesis chapter 4) without a set.
// The shape is scaled to unit area, its three face descriptors are computed (geodesic distance from the base,
// normal-vs-up angle, SDF; up by the descriptors' upright options), diffused over the mesh (t = 5) and clustered by
// mean-shift; the clusters are split into edge-connected segments and the small ones merged into the neighbour
// sharing the longest border (cosegPerObjectSegmentation).
//
// The defaults are finer than the co-segmentation's own (bandwidth 0.12, smallest segment 3%, at most 30): for
// clicking, a segment that straddles two parts costs brush work, a segment more costs one click. The bandwidth 0.06
// (with 3% and at most 50) was chosen by the rule pre-registered in docs/RESULTS.md ("Labelling whole segments with
// one click") on the dev half of the labeledDb classes: 14.7 segments per shape whose majority labels are 94.0%
// correct, against 10.3 and 91.4% for the co-segmentation's setting; 13.9 and 91.5% against 9.3 and 90.5% on the
// held-out half.
#include <vector>

#include "descriptors/coseg_descriptors.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

struct ShapeSegmentOptions {
  CosegFaceDescriptorOptions descriptors;  // face descriptors (SDF rays and seed, up and base)
  double bandwidth = 0.06;                 // mean-shift bandwidth, a fraction of each descriptor's range; (0, 1]
  double minSegmentArea = 0.03;            // segments below this fraction of the area are merged; [0, 1)
  int maxSegments =
      50;  // the smallest segments are merged beyond this (a mesh of more pieces keeps one per piece); >= 1
  int diffusionTime = 5;  // t of the descriptor diffusion (thesis: 5); >= 0
  double affinity = 0.1;  // descriptor-affinity width of the diffusion walk; > 0
};

struct ShapeSegments {
  std::vector<int> segments;  // per face, a segment id in [0, count); each segment edge-connected
  int count = 0;
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();  // the up the descriptors used (unit)
  int filledFaces = 0;  // faces whose descriptor was missing (no SDF hit, unreachable) and filled from neighbours
  Eigen::MatrixXd descriptors;  // the face descriptors (numFaces x 3), for segmentsFromDescriptors at another setting
};

// Pre: a mesh with faces of positive total area. Deterministic for the options (the SDF seed is theirs); does not
// depend on the thread count. Throws InvalidInput (no faces, no area, options out of range), SolverError (Embree),
// Cancelled. Progress: the descriptors take the first 80%.
ShapeSegments segmentShape(const Mesh& mesh, const ShapeSegmentOptions& options = {}, const RunControl& control = {});

// The steps after the descriptors alone, for a sweep over granularities without computing the descriptors again:
// `normalized` is the mesh scaled to unit area and `descriptors` its CosegFaceDescriptors::values (numFaces x 3).
// Returns per-face segment ids in [0, k). Throws InvalidInput (options, descriptors that do not fit).
std::vector<int> segmentsFromDescriptors(const Mesh& normalized, const Eigen::MatrixXd& descriptors,
                                         const ShapeSegmentOptions& options);

}  // namespace partscope
