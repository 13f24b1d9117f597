#pragma once
// Part correspondence of two shapes with a trained model (thesis chapter 3, eq. 3.1-3.4): the
// descriptors of both, p(l | D_f), feature pairing (3.4; skipped for the knowledge-only variant)
// and the joint labeling of the union graph by alpha-beta swap. A model label present on both
// shapes is a matched part. What `partscope-cli correspond` and the app's Tools > Part
// correspondence with another shape compute.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "mesh/mesh.h"
#include "methods/supervised/supervised.h"
#include "util/run_control.h"

namespace partscope {

struct CorrespondOptions {
  bool content = true;                    // inter-mesh arcs from feature pairing; false = knowledge only
  std::uint64_t seed = 1;                 // feature pairing's query sample
  std::filesystem::path descriptorCache;  // cache folder for the face descriptors (empty: none)
};

struct CorrespondedPart {
  int label = 0;                     // model label id
  double areaA = 0.0, areaB = 0.0;   // fraction of each shape's area with this label
  int segmentsA = 0, segmentsB = 0;  // edge-connected pieces of it on each shape
  bool matched() const { return segmentsA > 0 && segmentsB > 0; }
};

struct CorrespondenceResult {
  JointLabelingResult joint;            // labelsA, labelsB (model label ids), the arcs used, the energy
  std::vector<CorrespondedPart> parts;  // labels on at least one shape, in model label order
  double descriptorSeconds = 0.0;       // both shapes (0 when cached)
  double jointSeconds = 0.0;            // probabilities, pairing and joint labeling
};

// Throws InvalidInput (a model without pair classifier while content is on, meshes without faces,
// descriptor dims), SolverError, Cancelled. Deterministic for seed. Threading: parallel inside.
CorrespondenceResult correspondShapes(const SupervisedModel& model, const Mesh& a, const Mesh& b,
                                      const CorrespondOptions& options = {}, const RunControl& control = {});

}  // namespace partscope
