#pragma once
// Mirror symmetry for labelling: the plane a shape is symmetric about, the face each face's mirror image lands
// on, and a labelling copied from one side of the plane to the other (left <-> right names swapped). An annotator
// paints one half of a bilaterally symmetric shape (a person, an animal, an aeroplane, a chair) and the other half
// follows, as Blender's and ZBrush's X-mirror do, but about the shape's own plane rather than a coordinate plane of
// the file (many meshes are not centred on their plane of symmetry, or are turned).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mesh/labels.h"
#include "mesh/mesh.h"
#include "util/run_control.h"

namespace partscope {

// The plane normal . x = offset. Threading: a value.
struct MirrorPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit
  double offset = 0.0;
  double side(const Eigen::Vector3d& p) const { return normal.dot(p) - offset; }  // > 0: the side normal points to
  Eigen::Vector3d reflect(const Eigen::Vector3d& p) const { return p - 2.0 * side(p) * normal; }
};

enum class MirrorPlaneStart {
  Automatic,  // the coordinate planes and the principal planes through the centroid, each refined; the best kept
  X,          // the plane through the area centroid across the x axis (then refined unless refine is off)
  Y,
  Z,
  Given,  // MirrorPlaneOptions::given (set by hand, e.g. the bisector of two points a user picked), then refined
};

struct MirrorPlaneOptions {
  MirrorPlaneStart start = MirrorPlaneStart::Automatic;
  // Refinement: the surface is sampled, each sample reflected and matched to the closest point of the surface, and
  // the plane refitted to the matches (the normal along the principal direction of sample - match, the offset
  // through their midpoints), as ICP does for a rigid motion. Off: the starting plane as it is.
  bool refine = true;
  int samples = 2000;      // surface samples by area, [100, 100000]
  std::uint64_t seed = 1;  // of the samples
  MirrorPlane given;       // the start for MirrorPlaneStart::Given (a unit normal)
};

struct MirrorPlaneResult {
  MirrorPlane plane;
  // How symmetric the shape is about the plane: the mean distance from a reflected sample to the surface, in shares
  // of the bounding-box diagonal (a sample farther than 5% counts as 5%), and the share of the samples (by area)
  // whose reflection lies within 1% of the diagonal of the surface. A symmetric shape: ~0.001 and ~1.
  double meanDistance = 0.0;
  double matchedShare = 0.0;
};

// The plane of mirror symmetry. Deterministic for a seed; the same for any number of threads.
// Throws InvalidInput (a mesh without surface, options out of range), Cancelled. Threading: parallel inside (TBB).
MirrorPlaneResult findMirrorPlane(const Mesh& mesh, const MirrorPlaneOptions& options = {},
                                  const RunControl& control = {});

// The plane across which a and b are each other's mirror images (their perpendicular bisector): a start for
// MirrorPlaneStart::Given from two points a user picked, one on each side. Throws InvalidInput (a == b).
MirrorPlane bisectingPlane(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// The scores of MirrorPlaneResult for a given plane (a plane typed in, or a coordinate plane), on the samples of
// `options` (start and refine are not used). Throws InvalidInput as findMirrorPlane, and for a normal that is not
// a unit vector. Threading: parallel inside.
MirrorPlaneResult evaluateMirrorPlane(const Mesh& mesh, const MirrorPlane& plane,
                                      const MirrorPlaneOptions& options = {});

// Per face, the face the mirror image of its centroid lands on (the closest point of the surface, within
// maxDistance of the bounding-box diagonal), or -1 when no face is that near (a part without a twin). Not a
// bijection on an irregular mesh: two faces can share a mirror face. Throws InvalidInput (maxDistance not in (0, 1],
// a mesh without faces), Cancelled. Threading: parallel inside.
std::vector<int> mirrorFaceMap(const Mesh& mesh, const MirrorPlane& plane, double maxDistance = 0.02,
                               const RunControl& control = {});

// The polygon where the plane crosses the axis-aligned box [lo, hi] (where it crosses the box's 12 edges), its
// corners in order around the plane's normal; empty when the plane misses the box or only touches it. What the
// view draws of a mirror plane. Threading: pure.
std::vector<Eigen::Vector3d> planeBoxSection(const MirrorPlane& plane, const Eigen::Vector3d& lo,
                                             const Eigen::Vector3d& hi);

// The name of the same part on the other side: "left" and "right" swapped, in the case they are written, where they
// begin a word (at the start, after a character that is not a letter, or as a capitalised word after a lower-case
// letter) and end one (at the end, before a character that is not a lower-case letter): left_arm <-> right_arm,
// leftHand <-> rightHand (SMPL), Left Leg <-> Right Leg, LEFT <-> RIGHT; and a one-letter word l / r / L / R set
// off by '.', '_', '-' or ' ' at the start or the end (arm.L <-> arm.R as Blender names bones, l_arm <-> r_arm).
// Names without a side are returned as they are ("leg", "bright", "lefthand").
std::string mirroredLabelName(const std::string& name);

enum class MirrorSource {
  Automatic,  // the side with more labelled area
  Positive,   // the side the plane's normal points to
  Negative,
};

struct MirrorLabelOptions {
  MirrorPlane plane;
  MirrorSource from = MirrorSource::Automatic;
  bool swapSideNames = true;  // a left part's mirror image is labelled right (mirroredLabelName), added if absent
  double maxDistance = 0.02;  // as mirrorFaceMap, (0, 1]
};

struct MirrorLabelReport {
  int fromSide = 1;        // +1: copied from the positive side, -1: from the negative side
  int changedFaces = 0;    // faces whose label changed
  int unmatchedFaces = 0;  // faces of the other side whose mirror image is not near the surface (left as they were)
  double unmatchedAreaShare = 0.0;                         // their share of the other side's area
  std::vector<std::pair<std::string, std::string>> swaps;  // label names used with their mirror names, by name
};

// The labelling with the faces of one side labelled as their mirror images are: each face whose centroid lies on
// the other side takes the label of its mirror face (mirrorFaceMap) when that face lies on the copied side (or on
// the plane) and is labelled; every other face keeps its label, so nothing labelled is lost to a part without a
// twin. Labels keep their ids; a swapped name not yet present is appended (default colour).
// Pre: labels fit mesh. Throws InvalidInput (labels of the wrong size, a mesh without faces, options out of
// range), Cancelled. Threading: parallel inside.
Labeling mirrorLabels(const Mesh& mesh, const Labeling& labels, const MirrorLabelOptions& options,
                      MirrorLabelReport* report = nullptr, const RunControl& control = {});

// The id of the mirror name of `label` in `labels` (mirroredLabelName), appended with the default colour when
// absent; `label` itself when its name has no side, or for kUnlabelled.
int mirroredLabel(Labeling& labels, int label);

}  // namespace partscope
