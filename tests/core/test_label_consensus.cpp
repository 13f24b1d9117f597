// Tests of core/eval/label_consensus: labelings of a 10 x 10 grid of unit cells whose majority, disputed faces,
// agreements and Fleiss' kappa are known by construction or by hand; matching by name and by overlap (permuted and
// unnamed ids, a part the first labeling lacks); the example glasses with a label grown and shrunk (the majority
// of the three is the truth, exactly); the folder form; bad input and cancellation.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "eval/label_consensus.h"
#include "eval/labeling_accuracy.h"
#include "mesh/label_growth.h"
#include "mesh/labels.h"
#include "mesh/mesh_io.h"
#include "test_meshes.h"
#include "test_support.h"
#include "util/errors.h"

using namespace partscope;

namespace {

constexpr int kN = 10;
// Columns [0, split) labelled `left`, the others `right` (ids into names).
Labeling columns(int split, std::vector<std::string> names = {"left", "right"}, int left = 0, int right = 1) {
  Labeling l;
  for (const auto& n : names) l.labelId(n);
  l.faceLabels = test::gridColumnLabels(kN, [=](int i) { return i < split ? left : right; });
  return l;
}
void setColumn(Labeling& l, int i, int label) {
  for (int j = 0; j < kN; ++j) test::setGridCell(l.faceLabels, kN, i, j, label);
}
// The consensus label names per face (empty = unlabelled), to compare whatever the ids.
std::vector<std::string> namesPerFace(const Labeling& l) {
  std::vector<std::string> out;
  for (int id : l.faceLabels) out.push_back(id < 0 ? std::string() : l.names[static_cast<std::size_t>(id)]);
  return out;
}
ConsensusInput input(const Mesh& mesh, std::vector<const Labeling*> labelings) { return {&mesh, std::move(labelings)}; }
LabelConsensusOptions matching(LabelMatching m) {
  LabelConsensusOptions o;
  o.matching = m;
  return o;
}

}  // namespace

class TestLabelConsensus : public QObject {
  Q_OBJECT
 private slots:
  void identicalLabelingsAgreeEverywhere() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const Labeling a = columns(5);
    const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&a, &a, &a})});
    QCOMPARE(r.matchingUsed, LabelMatching::ByName);
    QCOMPARE(r.names, a.names);
    QCOMPARE(r.shapes[0].labels.faceLabels, a.faceLabels);
    QCOMPARE(r.shapes[0].unanimousArea, 1.0);
    QCOMPARE(r.shapes[0].disputedFaces, 0);
    QCOMPARE(r.shapes[0].kappa, 1.0);
    QCOMPARE(r.kappa, 1.0);
    QCOMPARE(r.sourceAgreement, (std::vector<double>{1.0, 1.0, 1.0}));
    QVERIFY(std::all_of(r.shapes[0].votes.begin(), r.shapes[0].votes.end(), [](int v) { return v == 3; }));
  }

  // Boundaries after 4, 5 and 6 columns: two of three put columns 4 on the left and 5 on the right, so the
  // consensus is the middle one; the outer two disagree with it on one column each.
  void theMajorityDecides() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const Labeling a = columns(4), b = columns(5), c = columns(6);
    const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&a, &b, &c})});
    QCOMPARE(r.shapes[0].labels.faceLabels, b.faceLabels);
    QCOMPARE(r.shapes[0].disputedFaces, 0);
    QCOMPARE(r.shapes[0].unanimousArea, 0.8);
    QVERIFY(std::abs(r.sourceAgreement[0] - 0.9) < 1e-12);
    QCOMPARE(r.sourceAgreement[1], 1.0);
    QVERIFY(std::abs(r.sourceAgreement[2] - 0.9) < 1e-12);
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const int column = (f / 2) % kN;
      QCOMPARE(r.shapes[0].votes[f], column == 4 || column == 5 ? 2 : 3);
    }
    // Fleiss' kappa by hand: 8/10 of the area unanimous (P = 1), 2/10 two against one (P = 1/3); left has
    // (4 + 5 + 6) / 30 of the ratings, right the rest.
    const double observed = 0.8 + 0.2 / 3.0, pl = 0.5, expected = pl * pl + (1 - pl) * (1 - pl);
    QVERIFY(std::abs(r.shapes[0].kappa - (observed - expected) / (1 - expected)) < 1e-12);
  }

  // Column 9 gets a third label from each: disputed, unlabelled, and with fillDisputed the label of column 8.
  void disputedFacesAndTheirFill() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<std::string> names = {"left", "right", "x", "y", "z"};
    Labeling a = columns(5, names), b = columns(5, names), c = columns(5, names);
    setColumn(a, 9, 2);
    setColumn(b, 9, 3);
    setColumn(c, 9, 4);
    const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&a, &b, &c})});
    QCOMPARE(r.matchingUsed, LabelMatching::ByName);
    QCOMPARE(r.names, (std::vector<std::string>{"left", "right"}));  // x, y, z won no face
    QCOMPARE(r.shapes[0].disputedFaces, 2 * kN);
    QVERIFY(std::abs(r.shapes[0].disputedArea - 0.1) < 1e-12);
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const bool lastColumn = (f / 2) % kN == 9;
      QCOMPARE(bool(r.shapes[0].disputed[f]), lastColumn);
      QCOMPARE(r.shapes[0].labels.faceLabels[f], lastColumn ? kUnlabelled : (f / 2) % kN < 5 ? 0 : 1);
      if (lastColumn) QCOMPARE(r.shapes[0].votes[f], 1);
    }
    LabelConsensusOptions fill;
    fill.fillDisputed = true;
    const LabelConsensusResult filled = computeLabelConsensus({input(mesh, {&a, &b, &c})}, fill);
    QCOMPARE(filled.shapes[0].filledFaces, 2 * kN);
    QCOMPARE(filled.shapes[0].labels.faceLabels, columns(5).faceLabels);
    // One vote is enough: the tie goes to the first labeling's label.
    LabelConsensusOptions one;
    one.minVotes = 1;
    const LabelConsensusResult first = computeLabelConsensus({input(mesh, {&a, &b, &c})}, one);
    QCOMPARE(first.shapes[0].disputedFaces, 0);
    QCOMPARE(namesPerFace(first.shapes[0].labels), namesPerFace(a));
    // All three needed: columns 0-8 agree, column 9 does not.
    LabelConsensusOptions all;
    all.minVotes = 3;
    QCOMPARE(computeLabelConsensus({input(mesh, {&a, &b, &c})}, all).shapes[0].disputedFaces, 2 * kN);
  }

  // Two of three leave column 0 unlabelled: it stays unlabelled, is not disputed, and a fill leaves it.
  void unlabelledCanWinAndIsNotFilled() {
    const Mesh mesh = test::planeGrid(kN, kN);
    Labeling a = columns(5), b = columns(5), c = columns(5);
    setColumn(a, 0, kUnlabelled);
    setColumn(b, 0, kUnlabelled);
    setColumn(a, 9, 0);  // and column 9: right, left, unlabelled -> disputed
    setColumn(c, 9, kUnlabelled);
    LabelConsensusOptions fill;
    fill.fillDisputed = true;
    const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&a, &b, &c})}, fill);
    QCOMPARE(r.shapes[0].disputedFaces, 2 * kN);
    QCOMPARE(r.shapes[0].filledFaces, 2 * kN);
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const int column = (f / 2) % kN;
      QCOMPARE(r.shapes[0].labels.faceLabels[f], column == 0 ? kUnlabelled : column < 5 ? 0 : 1);
      QCOMPARE(bool(r.shapes[0].disputed[f]), column == 9);
    }
    // eq. 4.12 with the vote as the truth (unfilled: columns 1-8): a leaves nothing of it unlabelled.
    QCOMPARE(r.shapes[0].sourceAgreement[0], 1.0);
  }

  // Fleiss' kappa by hand on two equal faces: both say A on one, A and B on the other.
  // P = (1 + 0) / 2, p_A = 3/4, p_B = 1/4, P_e = 10/16: kappa = (0.5 - 0.625) / 0.375 = -1/3.
  void kappaByHand() {
    const Mesh mesh = test::planeGrid(1, 1);
    QCOMPARE(mesh.numFaces(), 2);
    Labeling a, b;
    a.labelId("A");
    a.labelId("B");
    b = a;
    a.faceLabels = {0, 0};
    b.faceLabels = {0, 1};
    const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&a, &b})});
    QVERIFY(std::abs(r.shapes[0].kappa + 1.0 / 3.0) < 1e-12);
    QCOMPARE(r.shapes[0].labels.faceLabels, (std::vector<int>{0, kUnlabelled}));  // 1 of 2 is no majority
    QCOMPARE(r.shapes[0].disputedFaces, 1);
    // One category only: kappa is undefined.
    const LabelConsensusResult same = computeLabelConsensus({input(mesh, {&a, &a})});
    QVERIFY(same.shapes[0].kappa == 1.0 || std::isnan(same.shapes[0].kappa));
    Labeling allA = a;
    allA.faceLabels = {0, 0};
    QVERIFY(std::isnan(computeLabelConsensus({input(mesh, {&allA, &allA})}).shapes[0].kappa));
    // Over a set every shape weighs the same: a second shape in full agreement on both labels.
    const Mesh big = test::planeGrid(1, 5.0);
    Labeling split = a;
    split.faceLabels = {0, 1};
    const LabelConsensusResult set = computeLabelConsensus({input(mesh, {&a, &b}), input(big, {&split, &split})});
    // P = (0.5 + 1) / 2; p_A = (3/4 + 1/2) / 2, p_B = (1/4 + 1/2) / 2.
    const double observed = 0.75, pA = 0.625, pB = 0.375, expected = pA * pA + pB * pB;
    QVERIFY(std::abs(set.kappa - (observed - expected) / (1 - expected)) < 1e-12);
  }

  // Unnamed labels (.seg ids, co-segmentation clusters) in another order in each: matched by overlap over the
  // set, so the consensus is the first labeling; forced by name, the ids would disagree.
  void unnamedLabelsAreMatchedByOverlap() {
    const Mesh mesh = test::planeGrid(kN, kN);
    for (const std::vector<std::string>& names :
         {std::vector<std::string>{"0", "1", "2"}, std::vector<std::string>{"part0", "part1", "part2"}}) {
      Labeling a = columns(3, names, 0, 1), b = columns(3, names, 2, 0), c = columns(3, names, 1, 2);
      setColumn(a, 9, 2);
      setColumn(b, 9, 1);
      setColumn(c, 9, 0);
      setColumn(c, 8, 0);  // c differs from the others on column 8
      const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&a, &b, &c}), input(mesh, {&a, &b, &c})});
      QCOMPARE(r.matchingUsed, LabelMatching::Best);
      QCOMPARE(r.shapes[0].labels.faceLabels, a.faceLabels);
      QCOMPARE(r.shapes[1].labels.faceLabels, a.faceLabels);
      QCOMPARE(r.sourceToConsensus[1], (std::vector<int>{1, 2, 0}));
      QCOMPARE(r.sourceAgreement[0], 1.0);
      QVERIFY(std::abs(r.sourceAgreement[2] - 0.9) < 1e-12);
      const LabelConsensusResult byName =
          computeLabelConsensus({input(mesh, {&a, &b, &c})}, matching(LabelMatching::ByName));
      QVERIFY(byName.shapes[0].disputedFaces > mesh.numFaces() / 2);
    }
    // A labeling that adds a part the first never used still goes by name; one with mostly other names does not.
    Labeling extra = columns(5, {"left", "right", "extra"});
    setColumn(extra, 9, 2);
    const Labeling plain = columns(5);
    QCOMPARE(computeLabelConsensus({input(mesh, {&plain, &extra})}).matchingUsed, LabelMatching::ByName);
    Labeling mostlyOther = columns(5, {"left", "up", "down"});
    for (int i = 5; i < kN; ++i) setColumn(mostlyOther, i, 1);
    for (int i = 0; i < 4; ++i) setColumn(mostlyOther, i, 2);
    QCOMPARE(computeLabelConsensus({input(mesh, {&plain, &mostlyOther})}).matchingUsed, LabelMatching::Best);
    // Named labels the first labeling has are matched by name, even where the overlap would say otherwise.
    const Labeling a = columns(5), swapped = columns(5, {"left", "right"}, 1, 0);
    const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&a, &swapped, &swapped})});
    QCOMPARE(r.matchingUsed, LabelMatching::ByName);
    QCOMPARE(r.shapes[0].labels.faceLabels, swapped.faceLabels);
  }

  // The first labeling has one label over everything; the two others split the grid. The part the first lacks
  // becomes a consensus label of its own (added by the second labeling, matched by the third), and wins.
  void aPartTheFirstLabelingLacksSurvives() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const Labeling one = columns(0, {"all"}, 0, 0), b = columns(5, {"p", "q"}), c = columns(5, {"s", "t"});
    const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&one, &b, &c})});
    QCOMPARE(r.matchingUsed, LabelMatching::Best);
    QCOMPARE(r.names.size(), std::size_t(2));
    QCOMPARE(r.shapes[0].disputedFaces, 0);
    QCOMPARE(r.shapes[0].labels.faceLabels, columns(5).faceLabels);
    QCOMPARE(r.names[0], std::string("all"));
    QCOMPARE(r.names[1], std::string("q"));
    QCOMPARE(r.sourceToConsensus[2], (std::vector<int>{0, 1}));
    QVERIFY(std::abs(r.sourceAgreement[0] - 0.5) < 1e-12);
  }

  // Random labelings: three noisy, permuted copies of one labeling (unnamed ids) agree with it better than each
  // copy does.
  void noisyCopiesAgreeWithTheirSource() {
    const Mesh mesh = test::planeGrid(kN, kN);
    std::mt19937 rng(11);
    for (int trial = 0; trial < 10; ++trial) {
      Labeling base;
      for (const char* n : {"0", "1", "2", "3"}) base.labelId(n);
      base.faceLabels.resize(static_cast<std::size_t>(mesh.numFaces()));
      for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i) test::setGridCell(base.faceLabels, kN, i, j, (i / 5) + 2 * (j / 5));
      std::vector<Labeling> copies(3, base);
      for (Labeling& c : copies) {
        std::vector<int> perm = {0, 1, 2, 3};
        std::shuffle(perm.begin(), perm.end(), rng);
        for (int& l : c.faceLabels) {
          if (std::uniform_real_distribution<double>(0, 1)(rng) < 0.2)
            l = std::uniform_int_distribution<int>(0, 3)(rng);
          l = perm[static_cast<std::size_t>(l)];
        }
      }
      const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&copies[0], &copies[1], &copies[2]})});
      QCOMPARE(r.matchingUsed, LabelMatching::Best);
      QCOMPARE(r.names.size(), std::size_t(4));
      const Eigen::VectorXd& area = mesh.faceAreas();
      auto accuracy = [&](const Labeling& l) {
        return setLabelingAccuracy({{&area, &l.faceLabels, &base.faceLabels}}, l.numLabels(), base.numLabels()).mean;
      };
      for (double a : {accuracy(copies[0]), accuracy(copies[1]), accuracy(copies[2])})
        QVERIFY2(accuracy(r.shapes[0].labels) > a, qPrintable(QString("trial %1").arg(trial)));
    }
  }

  // Matched by overlap, the reference is the labeling that agrees best with the others, not the first: a noisy
  // first labeling is matched to the second (whose ids the consensus keeps, map identity), and still names the
  // labels it is matched to.
  void theReferenceAgreesBestWithTheOthers() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const std::vector<std::string> ids = {"0", "1", "2"};
    Labeling noisy = columns(3, {"a", "b", "c"}, 1, 2), clean = columns(3, ids, 0, 1), same = columns(3, ids, 2, 0);
    setColumn(clean, 9, 2);
    setColumn(same, 9, 1);
    setColumn(noisy, 9, 0);
    std::mt19937 rng(5);
    for (int& l : noisy.faceLabels)
      if (std::uniform_real_distribution<double>(0, 1)(rng) < 0.4) l = std::uniform_int_distribution<int>(0, 2)(rng);
    const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&noisy, &clean, &same})});
    QCOMPARE(r.matchingUsed, LabelMatching::Best);  // the others' names are not the first's
    QCOMPARE(r.sourceToConsensus[1], (std::vector<int>{0, 1, 2}));
    QCOMPARE(r.sourceToConsensus[2], (std::vector<int>{1, 2, 0}));
    QCOMPARE(r.sourceToConsensus[0], (std::vector<int>{2, 0, 1}));
    QCOMPARE(r.names, (std::vector<std::string>{"b", "c", "a"}));
    QCOMPARE(r.shapes[0].labels.faceLabels, clean.faceLabels);
    QCOMPARE(r.sourceAgreement[1], 1.0);
    QVERIFY(r.sourceAgreement[0] < 0.9);
  }

  // A source without a labeling of a shape does not vote there: the majority is of the others.
  void aMissingLabelingDoesNotVote() {
    const Mesh mesh = test::planeGrid(kN, kN);
    const Labeling a = columns(4), b = columns(5), c = columns(6);
    const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&a, &b, &c}), input(mesh, {&a, nullptr, &c})});
    QCOMPARE(r.shapes[1].sources, 2);
    QCOMPARE(r.shapes[1].sourceAgreement[1], -1.0);
    QCOMPARE(r.shapes[1].disputedFaces, 2 * 2 * kN);  // columns 4 and 5: one against one
    QCOMPARE(r.sourceAgreement[1], 1.0);              // over the one shape it labels
  }

  // The example glasses: the truth, the truth with its first label grown by two rings and shrunk by two rings.
  // Where one of the edits moved the boundary the other two keep the truth, so the consensus is the truth.
  void grownAndShrunkCopiesVoteBackTheTruth() {
    const std::filesystem::path dir = test::examples() / "glasses";
    for (const char* name : {"46", "53"}) {
      const Mesh mesh = readMesh(dir / (std::string(name) + ".off"));
      const Labeling truth = readLabels(dir / (std::string(name) + "_labels.txt"), mesh);
      LabelGrowthOptions two;
      two.rings = 2;
      Labeling grown = truth, shrunk = truth;
      grown.faceLabels = growLabel(mesh, truth.faceLabels, 0, two).labels;
      shrunk.faceLabels = shrinkLabel(mesh, truth.faceLabels, 0, two).labels;
      QVERIFY(grown.faceLabels != truth.faceLabels && shrunk.faceLabels != truth.faceLabels);
      const LabelConsensusResult r = computeLabelConsensus({input(mesh, {&grown, &truth, &shrunk})});
      QCOMPARE(r.matchingUsed, LabelMatching::ByName);
      QCOMPARE(namesPerFace(r.shapes[0].labels), namesPerFace(truth));
      QCOMPARE(r.sourceAgreement[1], 1.0);
      QVERIFY(r.sourceAgreement[0] < 1.0 && r.sourceAgreement[2] < 1.0);
      QVERIFY(r.shapes[0].kappa > 0.5 && r.shapes[0].kappa < 1.0);
      qInfo("glasses %s: kappa %.3f, agreement %.4f / %.4f", name, r.shapes[0].kappa, r.sourceAgreement[0],
            r.sourceAgreement[2]);
    }
  }

  void aFolderOfLabelingsPerSource() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const std::filesystem::path root(tmp.path().toStdString()), shapes = root / "shapes";
    for (const char* d : {"shapes", "s1", "s2", "s3"}) std::filesystem::create_directories(root / d);
    const Mesh mesh = test::planeGrid(kN, kN);
    for (const char* n : {"a", "b", "c", "d"}) writeMesh(shapes / (std::string(n) + ".off"), mesh);
    const Labeling l4 = columns(4), l5 = columns(5), l6 = columns(6);
    writeLabels(shapes / "a.json", mesh, l4);  // the labels beside the meshes are one source
    writeLabels(root / "s1" / "a.seg", mesh, l5);
    writeLabels(root / "s2" / "a.json", mesh, l6);
    writeLabels(root / "s1" / "b.seg", mesh, l4);
    writeLabels(root / "s2" / "b.json", mesh, l6);
    std::ofstream(root / "s3" / "b.json", std::ios::binary) << "{ not json";
    writeLabels(root / "s3" / "b.seg", mesh, l5);   // not read: b.json comes first by name
    writeLabels(root / "s1" / "c.json", mesh, l4);  // c: one labeling only; d: none
    LabelConsensusOptions names;
    names.matching = LabelMatching::ByName;
    const FolderConsensusReport r =
        consensusOfFolders(shapes, {shapes, root / "s1", root / "s2", root / "s3"}, root / "out", names);
    QCOMPARE(r.shapes.size(), std::size_t(2));
    QCOMPARE(r.shapes[0].name, std::string("a"));
    QCOMPARE(r.shapes[0].sources, 3);
    QCOMPARE(r.shapes[1].sources, 2);
    QCOMPARE(r.skipped.size(), std::size_t(2));
    QCOMPARE(r.skipped[0].first, std::string("c"));
    QCOMPARE(r.skipped[1].first, std::string("d"));
    QCOMPARE(r.problems.size(), std::size_t(1));
    QCOMPARE(r.problems[0].first, std::string("b"));
    QVERIFY(r.problems[0].second.find("b.json") != std::string::npos);
    // a: the .seg file's labels are named "0", "1": forced by name they are other labels, so columns 4 and 5
    // are one against one against one.
    const Labeling a = readLabels(root / "out" / "a.json", mesh);
    QCOMPARE(a.faceLabels[0], a.findLabel("left"));
    QVERIFY(r.shapes[0].disputedArea > 0.0);
    // b: "0" and "1" against left and right, one against one everywhere.
    QCOMPARE(r.shapes[1].disputedArea, 1.0);
    const Labeling b = readLabels(root / "out" / "b.json", mesh);
    QVERIFY(std::all_of(b.faceLabels.begin(), b.faceLabels.end(), [](int l) { return l == kUnlabelled; }));
    QVERIFY(!std::filesystem::exists(root / "out" / "c.json"));
    // Best matching (Auto: the .seg names are placeholders): a is the middle labeling.
    const FolderConsensusReport best = consensusOfFolders(shapes, {shapes, root / "s1", root / "s2"}, root / "out2");
    QCOMPARE(best.matchingUsed, LabelMatching::Best);
    QCOMPARE(namesPerFace(readLabels(root / "out2" / "a.json", mesh)), namesPerFace(l5));
    QCOMPARE(best.shapes[1].disputedArea, 0.2);                               // b: columns 4 and 5, one against one
    QCOMPARE(readLabels(shapes / "a.json", mesh).faceLabels, l4.faceLabels);  // the inputs stay
    // Bad input: one source, the output over an input, a source that is not a folder.
    QVERIFY_THROWS_EXCEPTION(InvalidInput, consensusOfFolders(shapes, {root / "s1"}, root / "out3"));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, consensusOfFolders(shapes, {root / "s1", root / "s2"}, root / "s2"));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, consensusOfFolders(shapes, {root / "s1", root / "s2"}, shapes));
    QVERIFY_THROWS_EXCEPTION(IoError, consensusOfFolders(shapes, {root / "s1", root / "nowhere"}, root / "out3"));
    QVERIFY(!std::filesystem::exists(root / "out3"));
  }

  void badInputAndCancel() {
    const Mesh mesh = test::planeGrid(kN, kN), other = test::planeGrid(3, 3);
    const Labeling a = columns(5), b = columns(4);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeLabelConsensus({}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeLabelConsensus({input(mesh, {&a})}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeLabelConsensus({input(mesh, {&a, &b}), input(mesh, {&a})}));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeLabelConsensus({ConsensusInput{nullptr, {&a, &b}}}));
    try {
      computeLabelConsensus({input(mesh, {&a, &b}), input(other, {&a, &b})});
      QFAIL("a labeling that does not fit its mesh was accepted");
    } catch (const InvalidInput& e) {
      QVERIFY2(std::string(e.what()).find("shape 1") != std::string::npos, e.what());
      QVERIFY2(std::string(e.what()).find("labeling 1") != std::string::npos, e.what());
    }
    LabelConsensusOptions o;
    o.minVotes = 3;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeLabelConsensus({input(mesh, {&a, &b})}, o));
    o.minVotes = -1;
    QVERIFY_THROWS_EXCEPTION(InvalidInput, computeLabelConsensus({input(mesh, {&a, &b})}, o));
    auto token = std::make_shared<CancelToken>();
    token->cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled, computeLabelConsensus({input(mesh, {&a, &b})}, {}, RunControl({}, token)));
  }
};

QTEST_APPLESS_MAIN(TestLabelConsensus)
#include "test_label_consensus.moc"
