// One shape's candidate segments (shape_segments.h): stages 1-2 of the co-segmentation on a single mesh.
#include "methods/coseg/shape_segments.h"

#include <algorithm>
#include <cmath>

#include "methods/coseg/coseg.h"
#include "util/errors.h"

namespace partscope {

namespace {
CosegOptions segmentationOptions(const ShapeSegmentOptions& options) {
  // Checked here, with the option's name, before the descriptors take their time.
  if (!(options.bandwidth > 0.0 && options.bandwidth <= 1.0))
    throw InvalidInput("segments: the bandwidth must be in (0, 1]");
  if (!(options.minSegmentArea >= 0.0 && options.minSegmentArea < 1.0))
    throw InvalidInput("segments: the smallest segment must be a fraction in [0, 1) of the area");
  if (options.maxSegments < 1) throw InvalidInput("segments: at most N segments needs N >= 1");
  if (options.diffusionTime < 0) throw InvalidInput("segments: the diffusion time must be >= 0");
  if (!(options.affinity > 0.0 && std::isfinite(options.affinity)))
    throw InvalidInput("segments: the affinity width must be > 0");
  CosegOptions o;
  o.meanShiftBandwidth = options.bandwidth;
  o.minSegmentArea = options.minSegmentArea;
  o.maxSegmentsPerShape = options.maxSegments;
  o.segmentationDiffusionTime = options.diffusionTime;
  o.segmentationAffinity = options.affinity;
  return o;
}
}  // namespace

std::vector<int> segmentsFromDescriptors(const Mesh& normalized, const Eigen::MatrixXd& descriptors,
                                         const ShapeSegmentOptions& options) {
  return cosegPerObjectSegmentation(normalized, descriptors, segmentationOptions(options));
}

ShapeSegments segmentShape(const Mesh& mesh, const ShapeSegmentOptions& options, const RunControl& control) {
  if (mesh.numFaces() == 0) throw InvalidInput("segments: the mesh has no faces");
  if (!(mesh.faceAreas().sum() > 0.0)) throw InvalidInput("segments: the mesh has no area (every face is degenerate)");
  const CosegOptions o = segmentationOptions(options);
  NormalizeOptions no;
  no.scale = ScaleMode::UnitArea;
  const Mesh normalized = normalizeMesh(mesh, no).mesh;
  const CosegFaceDescriptors d = computeCosegFaceDescriptors(normalized, options.descriptors, control.sub(0.0, 0.8));
  control.checkpoint(80, 100, "segments: mean-shift");
  ShapeSegments out;
  out.segments = cosegPerObjectSegmentation(normalized, d.values, o);
  out.count = out.segments.empty() ? 0 : *std::max_element(out.segments.begin(), out.segments.end()) + 1;
  out.up = d.upright.up;
  out.filledFaces = d.filledFaces;
  out.descriptors = d.values;
  control.checkpoint(100, 100, "segments");
  return out;
}

}  // namespace partscope
