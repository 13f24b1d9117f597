#pragma once
// Unsupervised co-segmentation of a set of shapes via descriptor-space spectral clustering
// (thesis chapter 4, [Sidi et al. 2011]). Stages:
//  1. face descriptors per shape (section 4.3; cached per mesh content + options);
//  2. per-object segmentation: mean-shift over faces in descriptor space, split by connectivity,
//     tiny segments merged (section 4.3);
//  3. segment descriptors, dissimilarity eq. 4.3, diffusion map eq. 4.4-4.5 of ALL segments of the
//     set, agglomerative centroid-linkage clustering into L clusters -> initial co-segmentation;
//  4. one Gaussian per cluster over face descriptors (eq. 4.7) with area priors (eq. 4.8);
//  5. per shape, alpha-expansion of eq. 4.9 with data term eq. 4.10 and smoothness eq. 4.11 ->
//     refined co-segmentation.
//
// "Diffusion distances with t = 5" for the per-object segmentation (section 4.3) are implemented
// as a documented approximation: a per-shape spectral embedding of 10K-50K faces is too costly, so
// the face descriptors are diffused for t = 5 steps of a lazy random walk on the mesh dual graph
// (transition weights: shared edge length x descriptor affinity), i.e. each face is represented by
// the expectation of the descriptors under its t-step transition distribution p(t, . | x) of eq.
// 4.6, and mean-shift runs on those. Euclidean distances between these expectations are the
// distances between p(t, . | x) projected on the descriptor functions.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "descriptors/coseg_descriptors.h"
#include "descriptors/face_descriptors.h"
#include "geometry/coalign.h"
#include "geometry/functional_map.h"
#include "learning/diffusion_map.h"
#include "learning/gaussian_model.h"
#include "mesh/mesh.h"
#include "methods/supervised/stump_boost.h"
#include "util/run_control.h"

namespace partscope {

struct CosegOptions {
  int numLabels = 4;                       // L: maximum number of part classes; >= 1
  CosegFaceDescriptorOptions descriptors;  // face descriptors (SDF rays, base detection)
  std::filesystem::path cacheFolder;       // descriptor cache folder; empty = no cache
  // Set-consistent orientation (thesis face descriptors only; see geometry/coalign.h). The shapes are
  // co-aligned to the medoid of the set, each shape's own up estimate (descriptors.upright.method)
  // is mapped to the reference frame, the set votes one up, and every shape gets it back in its own
  // frame (as CosegUprightMethod::Given). Off = every shape keeps its own estimate. Off by default:
  // on the 12 labeledDb classes it raised the initial mean but not the refined mean (docs/RESULTS.md,
  // "Set-consistent orientation").
  bool coalignSet = false;
  CoalignOptions coalign;         // samples, ICP rounds, reflections
  bool snapUpToFileAxes = false;  // own estimates and final ups snapped to the nearest signed file axis (modelled
                                  // data is axis-aligned; files disagree only on which axis is up)
  // Per-object segmentation.
  int segmentationDiffusionTime = 5;  // t of the per-object diffusion (thesis: 5); >= 0
  double segmentationAffinity = 0.1;  // descriptor-affinity width of the diffusion walk (descriptor units); > 0
  double meanShiftBandwidth = 0.12;   // bandwidth as a fraction of each descriptor's range; (0, 1]
  double minSegmentArea = 0.03;       // segments below this fraction of the shape area are merged; [0, 1)
  int maxSegmentsPerShape = 30;       // the smallest segments are merged beyond this; >= 1
  // Two sides of one thin part (pre-registered candidate OS, docs/RESULTS.md "Two sides of one thin
  // part"): after stage 2, segments A != B of one shape are merged when the inward rays of at least
  // oppositeSideShare of A's area end on B and vice versa (mergeOppositeSides). The top and bottom
  // of a seat have opposite normals and never meet in descriptor space; a tube sees itself and is
  // left alone. false = thesis.
  bool mergeOppositeSides = false;
  double oppositeSideShare = 0.5;  // (0, 1]
  // What a segment is attached to (pre-registered candidate CTX, docs/RESULTS.md "What a segment is
  // attached to"): true = eq. 4.3 gains the context of each segment, D'_ij = sqrt(D_ij^2 + sum_d
  // EMD^2(hc_i^d, hc_j^d)), where hc_s^d is the mean of the histograms h_t^d of the segments t adjacent
  // to s in its shape, weighted by shared boundary length (segmentContextHistograms). An antenna and a
  // leg look alike, but one hangs on the head and the other on the torso. false = thesis (default).
  bool segmentContext = false;
  // Labels that agree across shapes along the matches (pre-registered candidates DS and SYS,
  // docs/RESULTS.md "Labels that agree across shapes along the matches"): true = after stage 3, one
  // permutation of the L cluster ids per shape, chosen so that each segment and its most similar
  // segment (eq. 4.3) of every other shape carry the same id (learning/label_sync.h, area-weighted,
  // coordinate ascent with the Hungarian method). Unsupervised runs only. false = thesis (default).
  bool synchronizeLabels = false;
  // Where a face is on its shape (pre-registered candidate POS, docs/RESULTS.md "Where a part is on
  // the shape"): true = the set is rigidly co-aligned (geometry/coalign.h, its own seeded run, the
  // coalign options) and each face gets its position in the reference frame (coalignedFacePositions:
  // centred, unit RMS radius). Stage 3: eq. 4.3 gains one EMD term per coordinate, D'_ij =
  // sqrt(D_ij^2 + sum_k EMD^2(hp_i^k, hp_j^k)), hp = area-weighted histograms of the coordinate over
  // its 1st-99th percentile among the set's faces (histogramBins bins). Stages 4-5: the Gaussians
  // are over the three face descriptors and the three coordinates. Parts that look alike but sit in
  // different places (the fingers of a hand by their order, a plier's jaws and handles at its two
  // ends) differ then. The per-object segments (stage 2) and the up of each shape are unchanged.
  // false = thesis (default).
  bool positionFeatures = false;
  // Class models that see more than three descriptors (pre-registered candidate RG, docs/RESULTS.md "Class
  // models that see more than three descriptors"): K > 0 = the Gaussians of stages 4-5 are over the three
  // face descriptors (and the positions, with positionFeatures) and the first K principal components of the
  // orientation-free supervised columns (selfTrainDescriptors, cached per mesh): each column standardised by
  // its mean and standard deviation over the set's used shapes, faces weighted by area / shape area so that
  // each shape counts the same (learning/principal_components.h). Stages 1-3 are unchanged. One Gaussian
  // per class over three descriptors cannot tell apart parts whose base distance, normal angle and SDF
  // agree (a leg and an antenna, two fingers): from a perfect stage 3 the thesis's refinement falls from
  // 91.0% to 82.8% ("A perfect stage 3"). If a used shape has no supervised descriptors, the thesis's
  // features are used for every shape and a note says so. 0 = thesis (default).
  int richModelDimensions = 0;
  // Segment embedding and clustering.
  int histogramBins = 16;  // bins of the segment histograms h_i^d; >= 1
  // Face features of the eq. 4.3 histograms. Thesis = the three face descriptors of section 4.3.
  // Supervised (pre-registered candidate RS, docs/RESULTS.md "Rich segment features and a
  // self-trained refinement together") = the 70 orientation-free columns of selfTrainDescriptors,
  // each mapped to [0, 1] by its 1st-99th percentile over the set's faces; the three histogram terms
  // of eq. 4.3 become sqrt((3 / columns) sum_c EMD_c^2), so together they weigh as much as the
  // thesis's three. The per-object segments (stage 2) are unchanged.
  // Both (pre-registered candidate RSB, docs/RESULTS.md "Rich segment features beside the thesis's"):
  // the thesis's three histogram terms stay, and the 70 columns add one more, sqrt((3 / columns)
  // sum_c EMD_c^2), so eq. 4.3 keeps the up-dependent descriptors and gains the orientation-free ones.
  enum class SegmentFeatures { Thesis, Supervised, Both };
  SegmentFeatures segmentFeatures = SegmentFeatures::Thesis;
  // eq. 4.4-4.5: t = 3, 3 eigenvectors, sigma from the data with sigma^2 = 4 x the median distance to
  // the 5th nearest segment (with the 1st neighbour and scale 1 weakly linked segments became
  // singleton clusters: refined mean 64.2% vs 73.8% over the 12 classes, docs/RESULTS.md (co-segmentation)).
  DiffusionMapOptions diffusion{3, 3, 0.0, 5, 4.0, 1e-6, 0, {}};
  // eq. 4.3 adds the five terms (three histogram EMDs, area fraction, geometry triple) unweighted,
  // so the term with the widest spread over the set dominates. true = each term is divided by its
  // median over all segment pairs of the set first (every term then has median 1), a weight chosen
  // from the data. false = thesis.
  bool balanceDissimilarityTerms = false;
  // Clustering of the embedded segments. CentroidLinkage = thesis section 4.4 (diffusion map with
  // diffusion.dimensions coordinates, agglomerative centroid linkage). KMeans = standard spectral
  // clustering practice [Ng, Jordan and Weiss 2002]: max(diffusion.dimensions, L) diffusion
  // coordinates, weighted k-means++ with restarts, weights = segment area fraction (eq. 4.12 is
  // area-weighted, so slivers should not claim clusters).
  // Ward = area-weighted Ward linkage (learning/clustering.h) on the same embedding, weights = segment
  // area fractions: the accuracy of eq. 4.12 is area-weighted, and Ward does not spend a cluster on a
  // far group of slivers.
  // Spectral = self-tuning spectral clustering [Zelnik-Manor and Perona 2004] (pre-registered
  // candidate SC, docs/RESULTS.md "Self-tuning spectral clustering"): locally scaled affinity of the
  // eq. 4.3 dissimilarities (spectralScalingNeighbour), NJW normalisation, the L leading eigenvectors
  // with unit rows, area-weighted k-means++; the diffusion map is still computed and reported.
  // Matches = the same rounding as Spectral on the cross-shape match graph instead of an affinity of
  // all pairs (pre-registered candidate SY, docs/RESULTS.md "Matches between shapes instead of one
  // global affinity"; learning/diffusion_map.h crossGroupMatchGraph): each segment is linked to its
  // most similar segment (eq. 4.3) of every other shape, so two segments of one shape share a cluster
  // only when they match the same segments elsewhere. No sigma.
  // Subspace = low-rank-representation subspace clustering of the segment feature vectors (pre-registered
  // candidate LRR, docs/RESULTS.md "Segments in linear subspaces"; learning/subspace_affinity.h; Hu, Fan
  // and Liu 2012 co-segment shapes by subspace clustering): each segment's vector holds, per face descriptor, its
  // cumulative histogram divided by sqrt(bins) (so that the distance of two vectors is the root-mean-square counterpart
  // of the EMD of eq. 4.3), then a_i and g_i; the affinity of the shape interaction matrix of their best rank-L
  // approximation, then the same rounding as Spectral (NJW, L eigenvectors, unit rows, area-weighted
  // k-means++). No sigma; the diffusion map is still computed and reported.
  enum class Clustering { CentroidLinkage, KMeans, Ward, Spectral, Matches, Subspace };
  Clustering clustering = Clustering::CentroidLinkage;
  int spectralScalingNeighbour = 7;  // k of the local scales s_i (Spectral only; their k = 7); >= 1
  double minClusterFraction =
      0.02;  // clusters need >= this fraction of the set's segments, smaller ones join the nearest (0 = thesis); [0, 1)
  // Part-count prior (pre-registered candidate CV, docs/RESULTS.md "Every part class in most shapes"):
  // > 0 = with centroid linkage, a cluster also needs segments of >= ceil(minClusterCoverage x used
  // shapes) shapes to count as large (learning/clustering.h). 0 = off (default); [0, 1].
  double minClusterCoverage = 0.0;
  // Consensus of the grouping over subsets of the set (pre-registered candidate BG, docs/RESULTS.md
  // "A consensus of the grouping over subsets of the set"): > 0 = evidence accumulation [Fred and Jain
  // 2005]. Stage 3 as the default (eq. 4.3 restricted to the bag, diffusion map, centroid linkage with
  // the size rule) runs on this many seeded bags of ceil(baggingFraction x used shapes) shapes; the
  // segments are then grouped by average linkage on 1 - co-association (the share of the bags holding
  // both segments that put them in one cluster), with the same size rule. Centroid linkage only, no
  // coverage. 0 = off (default); >= 0.
  int baggingRounds = 0;
  double baggingFraction = 0.8;  // (0, 1]
  // Merging clusters across borders that are not creases (pre-registered candidate CM, docs/RESULTS.md "Merging
  // clusters across borders that are not creases"): > 1 = centroid linkage cuts the hierarchy into
  // K = min(overclusterFactor x L, segments) clusters (minimum size capped at segments / K), then the K clusters are
  // merged down to L where they meet on the shapes without a concave crease (mergeClustersAcrossSmoothBorders): the
  // pieces of one large part meet along smooth or convex borders, distinct parts along concave creases (the minima
  // rule). Centroid linkage only, no bagging. 1 = off (default); >= 1.
  int overclusterFactor = 1;
  double overclusterBorderShare = 0.1;  // a pair may merge when it shares this share of the smaller border; (0, 1]
  // Functional maps in the segment affinity (pre-registered candidate FMA, docs/RESULTS.md "Functional maps in the
  // segment affinity"): a functional map refined by ZoomOut between every ordered pair of used shapes
  // (core/geometry/functional_map.h: 60 Laplace-Beltrami eigenpairs, the wave kernel signature, 1000 faces drawn
  // per shape with the seed); for segments a of shape i and b of shape j, m_ab = the mean of the share of b's drawn
  // area the map j -> i puts in a and the share of a's the map i -> j puts in b; E_ab = tau_ij m_ab with tau_ij
  // the mean coverage of the two maps; eq. 4.4's W becomes W + g E, g giving E the total off-diagonal weight of W
  // (DiffusionMapOptions::extraAffinity). Stage 3 only; not with guidance. Off (default).
  bool mapAffinity = false;
  LaplaceBasisOptions mapBasis;
  FunctionalMapOptions mapOptions;
  int mapSamples = 1000;  // faces drawn per shape (all when fewer); >= mapOptions.finalSize (a shape with fewer
                          // faces is left out of the maps, and named in CosegResult::mapFailures)
  // The seed of the faces drawn for the maps; 0 = the run's seed. A diagnostic: it tells the maps' share of the
  // variation over seeds from the rest's (the SDF rays), docs/RESULTS.md "Where FMA's variation over seeds comes from".
  std::uint64_t mapSeed = 0;
  // How each shape's faces for the maps are drawn (pre-registered candidate EVEN, docs/RESULTS.md "An even draw of the
  // maps' faces"). Random (default): mapSamples faces at random with the seed (mapSeed), each weighing its own area.
  // Even: farthest-point sampling on the face centroids (evenFaceSample, core/geometry/functional_map.h), each sample
  // weighing its Voronoi area; no seed, so the maps are the same for every seed (one cache file per set).
  enum class MapDraw { Random, Even };
  MapDraw mapDraw = MapDraw::Random;
  // Statistical model and refinement.
  // eq. 4.7: one Gaussian per cluster, as in the thesis (components = 1). components = K > 1 = a
  // mixture of K Gaussians per cluster fitted by EM (pre-registered candidate GM3, docs/RESULTS.md
  // "Parts with several modes"): a part whose faces form several descriptor groups (the top and the
  // bottom of a seat, legs of different heights) is then modelled by one component each.
  GaussianFitOptions gaussian;
  // Class models adapted to each shape (pre-registered candidate SA, docs/RESULTS.md "Class models adapted to each
  // shape"): stage 5 scores a shape's faces with the set's models of stage 4, each translated toward that shape's
  // own faces of the class by the empirical-Bayes shrinkage of shapeAdaptedShifts (learning/gaussian_model.h; the
  // units of evidence are the stage-2 segments, the weights area / shape area), so that a part's model follows
  // the part of each shape by as much as the shapes of the set differ. Covariances and priors stay the set's.
  // Off (default).
  bool shapeAdaptedModels = false;
  bool refine = true;  // run stage 5
  // Rounds of stage 4 + 5. The thesis fits the models once, to the initial clusters (1). Each later
  // round refits the Gaussians and priors to the previous round's refined labels of the whole set
  // and runs the alpha-expansion again from them (EM-style alternation, as in GrabCut [Rother et
  // al. 2004]): faces the refinement moved stop pulling their old class's model. >= 1.
  int refineRounds = 1;
  // What stage 5 labels. Faces = thesis eq. 4.9 over the faces. Segments = the same energy over the
  // labelings constant on every stage-2 segment (contractLabelingProblem: a segment's data cost is
  // the sum of its faces', the smoothness between two segments the sum over their shared edges), so
  // the refinement reassigns whole segments and keeps stage 2's boundaries; a segment starts from the
  // label most of its faces carry. Pre-registered candidate SEG (docs/RESULTS.md "Refining whole
  // segments"); off by default.
  enum class RefineUnit { Faces, Segments };
  RefineUnit refineUnit = RefineUnit::Faces;
  // Data term of stage 5. Gaussian = thesis eq. 4.10 (the models of stage 4). SelfTrained = a
  // discriminative data term trained on the set's own initial labels, no ground truth: the shapes
  // are split into selfTrainFolds folds (seeded), and each shape's p(c | f) comes from one-vs-rest
  // GentleBoost classifiers (supervised/supervised.h, stage 1 only) trained on the other folds'
  // shapes, over the orientation-free supervised face descriptors (selfTrainDescriptors, 70
  // columns); cost -log max(p, 1e-4). A shape is relabelled by what the rest of the set agrees on.
  // Off by default (pre-registered candidate, docs/RESULTS.md "A self-trained discriminative data term").
  enum class DataTerm { Gaussian, SelfTrained };
  DataTerm dataTerm = DataTerm::Gaussian;
  int selfTrainFolds = 4;                      // >= 2 (fewer shapes: one fold per shape)
  FaceDescriptorOptions selfTrainDescriptors;  // cacheDir empty = cacheFolder
  StumpBoostOptions selfTrainBoost;            // per-cluster classifiers (150 stumps)
  int selfTrainFacesPerShape = 1500;           // training faces per shape (as trainSupervised); >= 10
  // Guided mode: used when at least one input shape carries exampleLabels (docs/RESULTS.md,
  // "Co-segmentation guided by a few labelled shapes"). Stage 3 is replaced: example segments take
  // the area-majority example label of their faces, and the labels spread to the other segments
  // over cross-shape eq. 4.3 dissimilarities. Propagate = Prim's order (the unlabelled segment
  // nearest to any labelled segment of another shape takes its label next, so labels travel
  // through intermediate shapes); Nearest = each segment takes the label of its most similar
  // example segment of another shape. Label ids are then the examples' ids in [0, numLabels),
  // stage 4 fits all shapes' initial labels, stage 5 leaves the example shapes as they are.
  enum class Guidance { Propagate, Nearest };
  Guidance guidance = Guidance::Propagate;
  // Names of the label ids in written output (guided mode: the examples' vocabulary); empty or
  // fewer than numLabels = part0..part{L-1}.
  std::vector<std::string> labelNames;
  // Diagnostic (eval coseg --oracle-stage3): the example labels decide only their segments'
  // clusters (area majority), faces take their segment's cluster, and every shape, examples
  // included, is modelled (stage 4) and refined (stage 5) as usual. With the ground truth as the
  // examples this is a perfect stage 3 on the stage-2 segments: the initial labeling is the segment
  // oracle, and the refined one the ceiling of stages 4-5 for these segments. false = guided mode.
  bool exampleSegmentsOnly = false;
  // Ensemble over seeds (pre-registered candidate ER3, docs/RESULTS.md "An ensemble over seeds"):
  // > 1 = the whole pipeline (stages 1-5) runs this many times, with seeds seed, seed + 1, ...; run
  // `seed` is the reference. Each other run's cluster ids are mapped to the reference's by the
  // Hungarian method on their overlap (area(f) / area(shape of f) summed over the set's faces, on the
  // refined labels; the same map serves the initial ones), and every face takes the label most runs
  // give it (ties: the reference's label when it is among the most given, else the smallest id), for
  // the initial and the refined labels separately, with no smoothing after. A run with another number
  // of clusters does not vote (a note). Everything else in the result (segments, clusters, sigma,
  // refinedEnergy, ...) is the reference run's. 1 = off (default); >= 1.
  // Medoid (pre-registered candidate EM3, docs/RESULTS.md "The medoid of runs over seeds"): instead of
  // a vote, the whole result of the one run that agrees best with the others is returned (the largest
  // sum over the other runs of alignLabelIds' agreement on the refined labels; ties: the lower seed), so
  // labels, segments and clusters stay one coherent run.
  enum class EnsembleMode { Vote, Medoid };
  int ensembleRuns = 1;
  EnsembleMode ensembleMode = EnsembleMode::Vote;
  double dataWeight = 1.0;        // omega_data of eq. 4.10; > 0
  double smoothnessWeight = 3.0;  // overall factor on eq. 4.11 (edge lengths are divided by the mean edge length); >= 0
  double minDihedral = 1e-3;      // guard for -log(theta / pi) at theta = 0, radians; (0, pi)
  // Pre-registered candidate CX (docs/RESULTS.md "Boundaries on concave creases in the refinement"):
  // eq. 4.11 takes theta' = convexAngleScale x theta on a convex or flat edge (FaceAdjacency's concave
  // flag unset) and theta on a concave one, so a boundary is cheap only on a concave crease (the minima
  // rule; the supervised pipeline's factor is 1/5). 1 = the thesis (default); (0, 1].
  double convexAngleScale = 1.0;
  double maxDataCost = 30.0;    // cap of -log p(c|f) (keeps costs finite); > 0
  int maxExpansionCycles = 10;  // alpha-expansion sweeps; >= 1
  std::uint64_t seed = 1;       // every random step (SDF rays, EM init)
  bool parallel = true;         // per-shape stages in parallel (TBB); results do not depend on it
};

struct CosegInputShape {
  std::string name;            // for reports
  const Mesh* mesh = nullptr;  // nullptr = failed to load (reported as skipped)
  std::string loadError;       // why it is null
  // Guided mode (CosegOptions::Guidance): per face, a label id in [0, numLabels) or -1 (unlabelled),
  // or nullptr (not an example). A labeling that does not fit the mesh is ignored with a warning.
  const std::vector<int>* exampleLabels = nullptr;
};

struct CosegShapeResult {
  std::string name;
  bool used = false;                  // took part in the co-segmentation
  bool example = false;               // guided mode: its example labels were used (and kept)
  std::string status;                 // "ok", or why the shape was skipped
  std::vector<std::string> warnings;  // non-fatal input problems (components, holes, degenerate faces)
  int numSegments = 0;                // candidate segments after stage 2
  std::vector<int> segments;          // per face: candidate segment id (empty when !used)
  std::vector<int> initialLabels;     // per face: cluster of its segment, in [0, numLabels)
  std::vector<int> refinedLabels;     // per face after stage 5 (= initial when refine is off)
  double refinedEnergy = 0.0;         // eq. 4.9 of the refined labeling
  bool descriptorsFromCache = false;
  int filledDescriptorFaces = 0;                 // faces whose descriptor was filled from neighbours
  Eigen::Vector3d up = Eigen::Vector3d::Zero();  // up used by the thesis descriptors (file coordinates)
  double coalignResidual = 0.0;                  // Chamfer distance to the reference after co-alignment
};

struct CosegStageTime {
  std::string stage;
  double seconds = 0.0;
};

struct CosegResult {
  std::vector<CosegShapeResult> shapes;  // same order as the input
  int numLabels = 0;                     // clusters actually produced (min(L, segments))
  int numSegments = 0;                   // segments of the whole set
  std::vector<int> segmentShape;         // per set segment: shape index
  std::vector<int> segmentCluster;       // per set segment: cluster id
  std::vector<int> segmentNearest;       // per set segment: most similar segment (eq. 4.3) of another shape, or -1
  std::vector<int> clusterSizes;         // segments per cluster
  // Per cluster: the shapes with at least one of its segments. A part class of a family is in most
  // of its shapes; a cluster in fewer than half of them is reported in notes (L may exceed the
  // set's part count, or the cluster is a descriptor mode of a few shapes).
  std::vector<int> clusterShapes;
  std::vector<double> clusterPriors;  // p(c_i) of eq. 4.8
  // Fit of the class models to the initial clusters: mean over shapes of the area-weighted mean of
  // log sum_i p(c_i) N(D_f; mu_i, Sigma_i) over the faces (eq. 4.7-4.8). Needs no ground truth.
  double modelLogLikelihood = 0.0;
  double sigma = 0.0;                                                       // kernel width of eq. 4.4 chosen/used
  std::array<double, kCosegDissimilarityTerms> dissimilarityTermMedians{};  // median of each eq. 4.3 term over pairs
  Eigen::VectorXd eigenvalues;                                              // leading eigenvalues of M (up to 10)
  bool disconnectedAffinity = false;                                        // second eigenvalue ~1
  Eigen::MatrixXd embedding;                                                // numSegments x 3 diffusion coordinates
  std::vector<CosegStageTime> timings;                                      // per stage, seconds
  std::vector<std::string> notes;  // set-level remarks (L reduced, disconnected graph, self-training fallbacks)
  int coalignReference = -1;       // index of the co-alignment reference shape (-1 = not co-aligned)
  // CosegOptions::synchronizeLabels: the area-weighted share of cross-shape matches whose two segments
  // carry one cluster id, before and after the per-shape permutations, and the sweeps run (0 = off).
  double syncAgreementBefore = 0.0;
  double syncAgreementAfter = 0.0;
  int syncSweeps = 0;
  // CosegOptions::mapAffinity: the factor g, the mean coverage of the maps, the shapes left out of the maps (their
  // eigenbasis failed; no map term), and the maps' seconds (also in timings).
  double mapAffinityScale = 0.0;
  double mapCoverage = 0.0;
  std::vector<std::string> mapFailures;
  bool mapsFromCache = false;  // the point maps were read from the cache folder (another L, the same set)
  // CosegOptions::shapeAdaptedModels: per class, the mean over the used shapes and the descriptor dimensions of the
  // share alpha by which the shape's model moved toward its own faces (the first round's; empty = off).
  std::vector<double> shapeAdaptation;
  // CosegOptions::ensembleRuns > 1: per other run (seed + 1, ...), the area-weighted share of the set's
  // faces (each shape weighing the same) whose aligned refined label equals the reference's; -1 for a run
  // that did not vote. Medoid mode: per run (seed, seed + 1, ...), its mean agreement with the other
  // voting runs (-1: did not vote), and the seed of the run returned.
  std::vector<double> ensembleAgreement;
  std::uint64_t ensembleSeed = 0;  // 0 = no ensemble
  bool guided = false;             // stage 3 was label propagation from example shapes
};

// Pre: options valid (InvalidInput otherwise). Shapes that cannot be processed are reported in
// their CosegShapeResult and skipped; InvalidInput only when no shape is usable.
// Throws InvalidInput, Cancelled. Threading: parallel inside; deterministic for a seed whatever
// the number of threads.
CosegResult cosegment(const std::vector<CosegInputShape>& shapes, const CosegOptions& options = {},
                      const RunControl& control = {});

// The two steps of the ensemble over seeds (CosegOptions::ensembleRuns), exposed for tests.
// alignLabelIds: maps one run's label ids to a reference run's. Per shape i, faces weigh
// faceAreas[i] / its sum (every shape weighs the same); O_ab = the weight of the faces with run label a
// and reference label b; the map maximises the total O (Hungarian method). agreement = that total /
// the number of shapes (1 = the runs agree everywhere up to the ids). Ids outside [0, numLabels) count
// nowhere. Pre: one labeling of each and the areas per shape, sizes agree. Throws InvalidInput. Pure.
struct LabelIdMap {
  std::vector<int> toReference;  // per run id: the reference id (-1 = none)
  double agreement = 0.0;
};
LabelIdMap alignLabelIds(const std::vector<const std::vector<int>*>& run,
                         const std::vector<const std::vector<int>*>& reference,
                         const std::vector<const Eigen::VectorXd*>& faceAreas, int numLabels);
// voteLabels: per face, the label most runs give; runs[0] is the reference (its own ids), runs[r] is
// mapped by maps[r] (numLabels entries; maps[0] is not read). Ties: the reference's label when it is
// among the most given, else the smallest id; a face no run labels keeps the reference's label.
// Pre: maps.size() == runs.size(), same face count. Throws InvalidInput. Pure.
std::vector<int> voteLabels(const std::vector<const std::vector<int>*>& runs, const std::vector<std::vector<int>>& maps,
                            int numLabels);

// medoidLabeling: of runs (each one labeling per shape, in the same ids space or not), the index of the
// one with the largest sum of alignLabelIds agreements with the others; ties: the lower index. With
// meanAgreement, each run's mean agreement with the others (1 for a single run). Throws InvalidInput.
std::size_t medoidLabeling(const std::vector<std::vector<const std::vector<int>*>>& runs,
                           const std::vector<const Eigen::VectorXd*>& faceAreas, int numLabels,
                           std::vector<double>* meanAgreement = nullptr);

// Stage 2 alone (exposed for tests and the GUI): candidate segments of one shape from its face
// descriptors. Returns per-face segment ids 0..k-1 (each an edge-connected set of faces).
std::vector<int> cosegPerObjectSegmentation(const Mesh& mesh, const Eigen::MatrixXd& faceDescriptors,
                                            const CosegOptions& options);

// Stage 2 helpers. Relabels so that every segment is edge-connected (components of equal labels).
std::vector<int> splitByConnectivity(const Mesh& mesh, const std::vector<int>& labels);
// Merges the two sides of thin parts: one ray per face from its centroid along the inward normal
// (own face skipped), counted only when it hits the inner side of a face (hit normal . ray > 0, as
// the SDF). h(A -> B) = area of A's faces whose ray ends on segment B / area of A. Segments A != B
// with h(A -> B) >= minShare and h(B -> A) >= minShare are merged (union-find over those mutual
// pairs, one pass); ids renumbered 0..k-1 by first face. Merged segments need not be
// edge-connected. Pre: segments.size() == numFaces, ids in [0, k); minShare in (0, 1].
// Throws InvalidInput, SolverError (Embree). Threading: parallel inside; deterministic.
std::vector<int> mergeOppositeSides(const Mesh& mesh, const std::vector<int>& segments, double minShare = 0.5);
// Context histograms of candidate CTX: for segment s, hc_s^d = sum_t w_st h_t^d / sum_t w_st over its
// neighbours t (w = shared boundary length, segmentBorders), for each face descriptor d; a segment
// without neighbours gets its own histograms. Pre: desc[s] is the descriptor of segment s of `segments`
// (desc.size() == numSegments). Throws InvalidInput.
std::vector<std::array<Eigen::VectorXd, kCosegFaceDescriptors>> segmentContextHistograms(
    const Mesh& mesh, const std::vector<int>& segments, const std::vector<CosegSegmentDescriptor>& desc);
// The merge of candidate CM (CosegOptions::overclusterFactor). faceClusters[i]: per face of meshes[i], a cluster id
// in [0, numClusters) (other ids count nowhere); a null mesh or labeling is skipped. Over the shapes, per pair of
// clusters a != b: B_ab = the length of the edges between a face of a and one of b, C_ab = the sum over them of
// length x theta / pi where the edge is concave (FaceAdjacency), 0 where it is flat or convex; P_a = sum_b B_ab. A pair
// may merge when B_ab >= borderShare x min(P_a, P_b); the one with the smallest C_ab / B_ab merges (ties: the lower
// pair of ids), the sums add up, until target clusters remain. When no pair may merge, the pair with the nearest
// centroids merges (centroids: rows of `centroids`, numClusters x d, averaged with `weights`, numClusters > 0).
// Returns per old id its new id in [0, target), numbered by the smallest old id of each. Pre: 1 <= target <=
// numClusters, sizes agree, borderShare in (0, 1]. Throws InvalidInput. Threading: pure.
std::vector<int> mergeClustersAcrossSmoothBorders(const std::vector<const Mesh*>& meshes,
                                                  const std::vector<const std::vector<int>*>& faceClusters,
                                                  int numClusters, int target, const Eigen::MatrixXd& centroids,
                                                  const Eigen::VectorXd& weights, double borderShare = 0.1);
// Merges segments smaller than minAreaFraction of the mesh area (and beyond maxSegments, the
// smallest) into the neighbour sharing the longest boundary; ids renumbered 0..k-1 by first face.
std::vector<int> mergeSmallSegments(const Mesh& mesh, const std::vector<int>& segments, double minAreaFraction,
                                    int maxSegments);

}  // namespace partscope
