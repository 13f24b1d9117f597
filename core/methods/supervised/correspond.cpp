#include "methods/supervised/correspond.h"

#include <chrono>

#include "mesh/export.h"
#include "util/errors.h"

namespace partscope {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Per model label: area fraction and number of connected pieces on one shape.
void tally(const Mesh& mesh, const std::vector<int>& labels, std::size_t numLabels, std::vector<double>& area,
           std::vector<int>& pieces) {
  area.assign(numLabels, 0.0);
  pieces.assign(numLabels, 0);
  int numSegments = 0;
  const std::vector<int> seg = labelSegments(mesh, labels, &numSegments);
  std::vector<char> counted(static_cast<std::size_t>(numSegments), 0);
  const double total = mesh.totalArea();
  for (std::size_t f = 0; f < labels.size(); ++f) {
    const int l = labels[f];
    if (l < 0 || static_cast<std::size_t>(l) >= numLabels) continue;
    area[static_cast<std::size_t>(l)] += total > 0.0 ? mesh.faceAreas()[static_cast<Eigen::Index>(f)] / total : 0.0;
    if (!counted[static_cast<std::size_t>(seg[f])]) {
      counted[static_cast<std::size_t>(seg[f])] = 1;
      ++pieces[static_cast<std::size_t>(l)];
    }
  }
}
}  // namespace

CorrespondenceResult correspondShapes(const SupervisedModel& model, const Mesh& a, const Mesh& b,
                                      const CorrespondOptions& options, const RunControl& control) {
  if (options.content && model.pairClassifier.stumps.empty())
    throw InvalidInput(
        "correspond: the model has no pair classifier (it was trained on one shape); use the "
        "knowledge-only variant");
  if (a.numFaces() == 0 || b.numFaces() == 0) throw InvalidInput("correspond: a mesh without faces");
  CorrespondenceResult r;
  FaceDescriptorOptions d = model.descriptors;
  d.cacheDir = options.descriptorCache;
  const auto t0 = Clock::now();
  const FaceDescriptors da = computeFaceDescriptors(a, d, control.sub(0.0, 0.45)),
                        db = computeFaceDescriptors(b, d, control.sub(0.45, 0.9));
  r.descriptorSeconds = since(t0);
  const auto t1 = Clock::now();
  const Eigen::MatrixXd pa = labelProbabilities(model, a, da), pb = labelProbabilities(model, b, db);
  std::vector<InterArc> arcs;
  if (options.content) arcs = pairFeatures(model, a, da, b, db, options.seed);
  control.throwIfCancelled();
  r.joint = jointLabeling(model, a, pa, b, pb, arcs, model.weights, options.content, control.sub(0.9, 1.0));
  r.jointSeconds = since(t1);
  std::vector<double> areaA, areaB;
  std::vector<int> piecesA, piecesB;
  tally(a, r.joint.labelsA, model.labels.size(), areaA, piecesA);
  tally(b, r.joint.labelsB, model.labels.size(), areaB, piecesB);
  for (std::size_t l = 0; l < model.labels.size(); ++l)
    if (piecesA[l] > 0 || piecesB[l] > 0)
      r.parts.push_back({static_cast<int>(l), areaA[l], areaB[l], piecesA[l], piecesB[l]});
  return r;
}

}  // namespace partscope
