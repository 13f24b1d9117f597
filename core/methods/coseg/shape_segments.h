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
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "descriptors/coseg_descriptors.h"
#include "mesh/labels.h"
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
  Eigen::MatrixXd descriptors;  // the face descriptors (numFaces x 3), for resegmentShape at another setting
};

// Pre: a mesh with faces of positive total area. Deterministic for the options (the SDF seed is theirs); does not
// depend on the thread count. Throws InvalidInput (no faces, no area, options out of range), SolverError (Embree),
// Cancelled. Progress: the descriptors take the first 80%.
ShapeSegments segmentShape(const Mesh& mesh, const ShapeSegmentOptions& options = {}, const RunControl& control = {});

// The same shape at another setting from the descriptors of an earlier run (`previous`, of this mesh): only the steps
// after the descriptors run (a fraction of the time), and the result equals segmentShape(mesh, options) when the
// descriptor options are the same. Throws InvalidInput (options, descriptors that do not fit the mesh).
ShapeSegments resegmentShape(const Mesh& mesh, const ShapeSegments& previous, const ShapeSegmentOptions& options);

// A finer split of one segment, for a segment that straddles two parts (the Segments tool's Shift+click): the
// segment's faces alone are segmented again as segmentShape segments a shape, from the kept descriptors, with the
// bandwidth a fraction of the segment's own descriptor range (so the split is finer than the whole shape's segments
// wherever the segment varies little) and pieces under minPieceArea of the segment's area merged. The defaults were
// chosen by the rule pre-registered in docs/RESULTS.md ("Splitting a segment that straddles two parts") on the dev half
// of labeledDb: splitting each segment whose majority label covers under 90% of it gives 96.96% at 22.9 clicks per
// shape (the uniform smallest segment 1%: 96.21% at 35.4); held-out 95.55% at 29.3 (94.80% at 30.8).
struct SegmentSplitOptions {
  double bandwidth = 0.06;     // mean-shift bandwidth, a fraction of the segment's descriptor range; (0, 1]
  double minPieceArea = 0.10;  // pieces below this fraction of the segment's area are merged; [0, 1)
  int maxPieces = 8;           // at most this many pieces (the smallest merged beyond it); >= 1
  int diffusionTime = 5;       // t of the descriptor diffusion over the segment; >= 0
  double affinity = 0.1;       // descriptor-affinity width of the diffusion walk; > 0
};

// Splits segment `segment` of `current` (segmentShape or resegmentShape of this mesh, with its descriptors). The
// largest piece keeps the segment's id, the others get the ids current.count, current.count + 1, ... in order of
// their first face; every other segment keeps its faces and id. A segment that does not split (uniform descriptors,
// or pieces all too small) comes back as it was (count unchanged). Deterministic; the cost is that of the segment's
// faces, not the mesh's. Throws InvalidInput (segment out of range, segments or descriptors that do not fit the
// mesh, options out of range), Cancelled.
ShapeSegments splitSegment(const Mesh& mesh, const ShapeSegments& current, int segment,
                           const SegmentSplitOptions& options = {}, const RunControl& control = {});

// The segments like each segment, for labelling a repeated part with one click (the Segments tool's Ctrl+click gives
// a segment the label and the unlabelled faces of the segments like it): per segment, the other segments whose eq. 4.3
// dissimilarity to it is at most maxDissimilarity, in ascending id order. The segment descriptors are the
// co-segmentation's (computeCosegSegmentDescriptor from the kept face descriptors: a histogram of each descriptor,
// the share of the shape's area, the linear/planar/spherical triple). The default threshold 0.40 was chosen by the rule
// pre-registered in docs/RESULTS.md ("Labelling a segment and the segments like it") on the dev half of labeledDb (the
// largest of the grid {0.05, ..., 0.40}): a simulated annotator labels every segment with 8.3 clicks per dev shape
// instead of 14.7; held-out 7.7 instead of 13.9 (8.1 when every unlabelled segment is taken as like).
struct SimilarSegmentOptions {
  double maxDissimilarity = 0.40;  // eq. 4.3 threshold; >= 0 and finite
  int bins = 16;                  // histogram bins per face descriptor (the co-segmentation's 16); >= 1
};
// Deterministic. Throws InvalidInput (segments or descriptors that do not fit the mesh, options out of range),
// Cancelled. Cost: one pass over the faces, then the pairs of segments.
std::vector<std::vector<int>> similarSegments(const Mesh& mesh, const ShapeSegments& segments,
                                              const SimilarSegmentOptions& options = {},
                                              const RunControl& control = {});

// The segments as a labeling: one label per segment, named "segment 1", "segment 2", ... in id order.
Labeling segmentLabeling(const ShapeSegments& segments);

// Every mesh of a folder segmented alone, written atomically as out/<stem>.json (segmentLabeling), in file-name
// order. A mesh that does not read, has no surface, shares its stem with another file or fails is skipped with the
// reason; out is created only when there is a shape to write. Throws IoError (folder is not a folder, out cannot be
// written), InvalidInput (out is the folder itself: the files would shadow the shapes' label files), Cancelled.
struct FolderSegmentsReport {
  struct Shape {
    std::string name;  // the mesh's stem
    std::filesystem::path out;
    int faces = 0;
    int segments = 0;
    double seconds = 0.0;
  };
  std::vector<Shape> written;
  std::vector<std::pair<std::string, std::string>> skipped;  // file name, why
};
FolderSegmentsReport segmentFolder(const std::filesystem::path& folder, const std::filesystem::path& out,
                                   const ShapeSegmentOptions& options = {}, const RunControl& control = {});

}  // namespace partscope
