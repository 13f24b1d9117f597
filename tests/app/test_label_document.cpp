// LabelDocument: undo restores exactly, strokes merge, palette edits renumber consistently,
// save + reload is byte-identical, autosave recovers, bad input is rejected.
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <sstream>

#include "gui_test_support.h"
#include "label_document.h"
#include "mesh/mesh_io.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"

using namespace partscope;
using partscope::app::LabelDocument;

namespace {
std::string bytes(const QString& path) { return readFileToString(std::filesystem::path(path.toStdString())); }
}  // namespace

class TestLabelDocument : public QObject {
  Q_OBJECT
  QTemporaryDir tmp;
  QString meshPath;
  std::shared_ptr<const Mesh> sphere;

  // The sphere's two halves in labels a and b, split by a ragged boundary around the equator (a
  // wavy curve the min cut of Smooth boundary straightens).
  void paintRaggedHalves(LabelDocument& doc, int a, int b) {
    std::vector<int> fa, fb;
    for (int f = 0; f < sphere->numFaces(); ++f) {
      const Eigen::Vector3d c = sphere->faceCentroids().row(f).transpose();
      (c.z() > 0.35 * std::sin(6.0 * std::atan2(c.y(), c.x())) ? fa : fb).push_back(f);
    }
    doc.paintFaces(fa, a);
    doc.paintFaces(fb, b);
  }

 private slots:
  void initTestCase() {
    QVERIFY(tmp.isValid());
    sphere = std::make_shared<const Mesh>(test::icosphere(2));  // 320 faces
    meshPath = tmp.path() + "/sphere.off";
    writeMesh(meshPath.toStdString(), *sphere);
  }

  void paintRecordsOnlyChangesAndUndoRestoresExactly() {
    LabelDocument doc;
    doc.openMesh(meshPath);
    QCOMPARE(doc.labeling().numLabels(), 0);
    doc.addLabel("a");
    doc.addLabel("b");
    QSignalSpy changed(&doc, &LabelDocument::facesChanged);
    const std::vector<int> start = doc.faceLabels();
    QCOMPARE(doc.paintFaces({1, 2, 3}, 0), 3);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(doc.paintFaces({2, 3, 4}, 0), 1);  // only face 4 changes
    QCOMPARE(changed.last().at(0).value<std::vector<int>>(), std::vector<int>{4});
    QCOMPARE(doc.paintFaces({2, 3}, 0), 0);  // nothing changes: nothing pushed
    const int steps = doc.undoStack()->count();
    QCOMPARE(doc.paintFaces({4, 5}, 1), 2);
    const std::vector<int> after = doc.faceLabels();
    QCOMPARE(after[4], 1);
    QCOMPARE(after[1], 0);
    doc.undoStack()->undo();
    QCOMPARE(doc.faceLabels()[4], 0);
    QCOMPARE(doc.faceLabels()[5], kUnlabelled);
    doc.undoStack()->redo();
    QCOMPARE(doc.faceLabels(), after);
    while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
    QCOMPARE(doc.faceLabels(), start);
    QCOMPARE(doc.labeling().numLabels(), 0);
    QVERIFY(steps >= 4);
  }

  // The consensus of label files: the open labels vote first; the result is the core's and one undo step; fewer
  // than two labelings and a file that does not fit are refused with nothing changed.
  void consensusOfLabelFiles() {
    LabelDocument doc;
    doc.openMesh(meshPath);
    const int a = doc.addLabel("a"), b = doc.addLabel("b");
    std::vector<int> up, down;
    for (int f = 0; f < sphere->numFaces(); ++f) (sphere->faceCentroids()(f, 1) > 0.0 ? up : down).push_back(f);
    doc.paintFaces(up, a);
    doc.paintFaces(down, b);
    const Labeling open = doc.labeling();
    // Two files: one all a, one as the open labels but with face 0 and its neighbours swapped.
    Labeling allA = open, swapped = open;
    std::fill(allA.faceLabels.begin(), allA.faceLabels.end(), a);
    for (int f : {0, 1, 2})
      swapped.faceLabels[static_cast<std::size_t>(f)] = 1 - open.faceLabels[static_cast<std::size_t>(f)];
    const QString fa = tmp.path() + "/all_a.json", fs = tmp.path() + "/swapped.seg";
    writeLabels(fa.toStdString(), *sphere, allA);
    writeLabels(fs.toStdString(), *sphere, swapped);
    const int steps = doc.undoStack()->index();
    LabelConsensusResult r = doc.loadConsensus({fa, fs}, true, {});
    QCOMPARE(doc.undoStack()->index(), steps + 1);
    const Labeling swappedRead = readLabels(fs.toStdString(), *sphere);  // the .seg names its labels "0" and "1"
    ConsensusInput in{sphere.get(), {&open, &allA, &swappedRead}};
    const Labeling expected = computeLabelConsensus({in}).shapes[0].labels;
    QCOMPARE(r.matchingUsed, LabelMatching::Best);  // the .seg file's labels are "0" and "1"
    QCOMPARE(doc.faceLabels(), expected.faceLabels);
    QCOMPARE(doc.labeling().names, expected.names);
    QCOMPARE(r.shapes[0].sources, 3);
    doc.undoStack()->undo();
    QCOMPARE(doc.faceLabels(), open.faceLabels);
    // Without the open labels: two files, a face counts only where both agree.
    r = doc.loadConsensus({fa, fa}, false, {});
    QCOMPARE(r.shapes[0].unanimousArea, 1.0);
    QCOMPARE(std::count(doc.faceLabels().begin(), doc.faceLabels().end(), 0), std::ptrdiff_t(sphere->numFaces()));
    doc.undoStack()->undo();
    const int before = doc.undoStack()->index();
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.loadConsensus({fa}, false, {}));
    QFile bad(tmp.path() + "/short.seg");
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("0\n1\n");
    bad.close();
    QVERIFY_THROWS_EXCEPTION(IoError, doc.loadConsensus({fa, bad.fileName()}, true, {}));
    QCOMPARE(doc.undoStack()->index(), before);
    QCOMPARE(doc.faceLabels(), open.faceLabels);
  }

  // Grow and shrink: one ring each, one undo step each, exactly the core's result; locked faces stay and a hidden
  // label neither grows nor gives faces; filling the unlabelled faces labels the whole (connected) sphere.
  void growShrinkAndFillUnlabelled() {
    LabelDocument doc;
    doc.openMesh(meshPath);
    const int a = doc.addLabel("a"), b = doc.addLabel("b");
    doc.paintFaces({0}, a);
    const std::vector<int> one = doc.faceLabels();
    const int steps = doc.undoStack()->index();
    QCOMPARE(doc.growLabel(a, 1), 3);  // a triangle's three neighbours
    QCOMPARE(doc.undoStack()->index(), steps + 1);
    QCOMPARE(doc.faceLabels(), partscope::growLabel(*sphere, one, a, {}).labels);
    const std::vector<int> four = doc.faceLabels();
    QCOMPARE(doc.shrinkLabel(a, 1), 3);  // back to the first face: its neighbours border unlabelled faces
    QCOMPARE(doc.faceLabels(), one);
    doc.undoStack()->undo();
    QCOMPARE(doc.faceLabels(), four);
    // b locked around face 0's ring: a grows only where b is not.
    const FaceAdjacency& adj = sphere->adjacency();
    std::vector<int> ring2;
    for (int f = 0; f < sphere->numFaces(); ++f)
      if (four[static_cast<std::size_t>(f)] == kUnlabelled)
        for (int e = adj.offsets[f]; e < adj.offsets[f + 1]; ++e)
          if (four[static_cast<std::size_t>(adj.neighbours[e])] == a) {
            ring2.push_back(f);
            break;
          }
    QVERIFY(ring2.size() >= 3);
    doc.paintFaces({ring2.front()}, b);
    doc.setLabelLocked(b, true);
    QCOMPARE(doc.growLabel(a, 1), static_cast<int>(ring2.size()) - 1);
    QCOMPARE(doc.faceLabels()[static_cast<std::size_t>(ring2.front())], b);
    QCOMPARE(doc.shrinkLabel(b, 1), 0);  // locked
    doc.setLabelLocked(b, false);
    doc.setLabelHidden(b, true);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.growLabel(b, 1));
    const std::vector<int> before = doc.faceLabels();
    const int changed = doc.fillUnlabelled();  // b hidden: its face stays, nothing takes b
    QCOMPARE(changed, static_cast<int>(std::count(before.begin(), before.end(), kUnlabelled)));
    QCOMPARE(std::count(doc.faceLabels().begin(), doc.faceLabels().end(), b), std::ptrdiff_t(1));
    QCOMPARE(std::count(doc.faceLabels().begin(), doc.faceLabels().end(), kUnlabelled), std::ptrdiff_t(0));
    QCOMPARE(doc.fillUnlabelled(), 0);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.shrinkLabel(7, 1));
  }

  // Mirror painting's paint: both lists in one undo step, a face in both takes the first label, locked faces stay,
  // a hidden label is refused. Mirror labels: the other side from its mirror images (left -> right added), locked
  // faces and faces that would take a hidden label stay, one undo step with the added label.
  void mirrorPaintAndMirrorLabels() {
    LabelDocument doc;
    doc.openMesh(meshPath);
    const int a = doc.addLabel("a"), b = doc.addLabel("b"), keep = doc.addLabel("keep");
    doc.paintFaces({5}, keep);
    doc.setLabelLocked(keep, true);
    const int steps = doc.undoStack()->index();
    QCOMPARE(doc.paintFaces({1, 2, 3}, a, {3, 4, 5}, b, "Paint"), 4);
    QCOMPARE(doc.facesLeftAlone(), 1);
    QCOMPARE(doc.faceLabels()[3], a);
    QCOMPARE(doc.faceLabels()[4], b);
    QCOMPARE(doc.faceLabels()[5], keep);
    QCOMPARE(doc.undoStack()->index(), steps + 1);
    doc.undoStack()->undo();
    for (int f : {1, 2, 3, 4}) QCOMPARE(doc.faceLabels()[static_cast<std::size_t>(f)], kUnlabelled);
    doc.setLabelHidden(b, true);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.paintFaces({1}, a, {2}, b, "Paint"));
    doc.setLabelHidden(b, false);
    doc.setLabelLocked(keep, false);
    doc.paintFaces({5}, kUnlabelled);

    // The icosphere is symmetric about x = 0: the positive side labelled left_leg (z > 0) and b (z <= 0).
    doc.renameLabel(a, "left_leg");
    std::vector<int> upper, lower, lockedThere;
    for (int f = 0; f < sphere->numFaces(); ++f) {
      const Eigen::Vector3d c = sphere->faceCentroids().row(f).transpose();
      if (c.x() > 1e-9) (c.z() > 0.0 ? upper : lower).push_back(f);
      if (c.x() < -0.3 && c.z() > 0.3) lockedThere.push_back(f);
    }
    doc.paintFaces(upper, a);
    doc.paintFaces(lower, b);
    doc.paintFaces(lockedThere, keep);
    doc.setLabelLocked(keep, true);
    doc.setLabelHidden(b, true);  // the faces that would take b stay as they are
    const Labeling before = doc.labeling();
    const int index = doc.undoStack()->index();
    const MirrorLabelReport r = doc.mirrorLabels(MirrorPlane{});
    QCOMPARE(r.fromSide, 1);
    QCOMPARE(doc.undoStack()->index(), index + 1);
    const int right = doc.findLabel("right_leg");
    QCOMPARE(right, 3);
    const std::vector<int> map = mirrorFaceMap(*sphere, MirrorPlane{});
    int changed = 0;
    for (int f = 0; f < sphere->numFaces(); ++f) {
      const int was = before.faceLabels[static_cast<std::size_t>(f)],
                now = doc.faceLabels()[static_cast<std::size_t>(f)];
      if (sphere->faceCentroids()(f, 0) >= -1e-9 || was == keep) {
        QCOMPARE(now, was);
        continue;
      }
      const int source = before.faceLabels[static_cast<std::size_t>(map[static_cast<std::size_t>(f)])];
      QCOMPARE(now, source == a ? right : was);  // b is hidden: those faces stay
      changed += now != was;
    }
    QVERIFY(changed > 20);
    QCOMPARE(r.changedFaces, changed);
    QVERIFY(doc.facesLeftAlone() > 0);  // the locked faces
    doc.undoStack()->undo();
    QCOMPARE(doc.labeling().names, before.names);
    QCOMPARE(doc.faceLabels(), before.faceLabels);
  }

  // Smooth boundary is ONE undo step and undo restores the exact labels.
  void smoothBoundaryIsOneUndoableStep() {
    LabelDocument doc;
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()));
    const int a = doc.addLabel("a"), b = doc.addLabel("b");
    paintRaggedHalves(doc, a, b);
    const std::vector<int> before = doc.faceLabels();
    const int steps = doc.undoStack()->count();
    const int changed = doc.smoothBoundary(a, b);
    QVERIFY(changed > 0);
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    const std::vector<int> after = doc.faceLabels();
    int diff = 0;
    for (std::size_t f = 0; f < after.size(); ++f) {
      diff += after[f] != before[f];
      QVERIFY(after[f] == a || after[f] == b);
    }
    QCOMPARE(diff, changed);
    doc.undoStack()->undo();
    QCOMPARE(doc.faceLabels(), before);
    doc.undoStack()->redo();
    QCOMPARE(doc.faceLabels(), after);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.smoothBoundary(a, 5));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.smoothBoundary(a, a));
  }

  // Locked labels: painting and erasing skip their faces (and count them), painting with a locked
  // label still adds faces, Smooth boundary changes only the unlocked side; locks follow their
  // labels by id through a rename and by name when ids shift (delete, its undo); reset clears them.
  void lockedLabelsKeepTheirFaces() {
    LabelDocument doc;
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()));
    const int a = doc.addLabel("a"), b = doc.addLabel("b"), c = doc.addLabel("c");
    QCOMPARE(doc.paintFaces({0, 1, 2}, a), 3);
    QCOMPARE(doc.paintFaces({3, 4}, b), 2);
    QSignalSpy locks(&doc, &LabelDocument::labelStatesChanged);
    doc.setLabelLocked(a, true);
    QCOMPARE(locks.count(), 1);
    doc.setLabelLocked(a, true);  // unchanged: no signal
    QCOMPARE(locks.count(), 1);
    doc.setLabelLocked(7, true);  // no such label: nothing
    QVERIFY(doc.isLabelLocked(a) && !doc.isLabelLocked(b) && !doc.isLabelLocked(7) && !doc.isLabelLocked(-1));
    QCOMPARE(doc.paintFaces({0, 1, 3, 5}, c), 2);  // 3 and 5 change; 0 and 1 are a's
    QCOMPARE(doc.facesLeftAlone(), 2);
    QCOMPARE(doc.faceLabels()[0], a);
    QCOMPARE(doc.faceLabels()[3], c);
    QCOMPARE(doc.paintFaces({2}, kUnlabelled), 0);  // the eraser too
    QCOMPARE(doc.facesLeftAlone(), 1);
    QCOMPARE(doc.faceLabels()[2], a);
    QCOMPARE(doc.paintFaces({6, 7}, a), 2);  // painting with the locked label adds faces
    QCOMPARE(doc.facesLeftAlone(), 0);
    // Rename keeps ids: the lock stays on a (now "a2").
    doc.renameLabel(a, "a2");
    QVERIFY(doc.isLabelLocked(a));
    // Deleting b shifts c down to id 1; locking c first: both locks follow by name.
    doc.setLabelLocked(c, true);
    doc.deleteLabel(b);
    QCOMPARE(doc.labeling().numLabels(), 2);
    QVERIFY(doc.isLabelLocked(0) && doc.isLabelLocked(1));
    doc.undoStack()->undo();  // b is back at id 1, unlocked; c at id 2, locked
    QVERIFY(doc.isLabelLocked(a) && !doc.isLabelLocked(b) && doc.isLabelLocked(c));
    // Smooth boundary between a ragged a / b boundary with a locked: no face of a changes.
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()));
    QVERIFY(!doc.isLabelLocked(0));
    const int sa = doc.addLabel("a"), sb = doc.addLabel("b");
    paintRaggedHalves(doc, sa, sb);
    const std::vector<int> before = doc.faceLabels();
    doc.smoothBoundary(sa, sb);  // unlocked
    const std::vector<int> free = doc.faceLabels();
    doc.undoStack()->undo();
    int aToB = 0, bToA = 0;
    for (std::size_t f = 0; f < before.size(); ++f) {
      aToB += before[f] == sa && free[f] == sb;
      bToA += before[f] == sb && free[f] == sa;
    }
    QVERIFY(aToB + bToA > 0);
    QVERIFY(aToB == 0 || bToA == 0);  // on this boundary the cut moves faces one way (90 faces b -> a)
    // Locking the side that gains faces changes nothing; locking the side that loses keeps all of it.
    doc.setLabelLocked(aToB > 0 ? sb : sa, true);
    QCOMPARE(doc.smoothBoundary(sa, sb), aToB + bToA);
    QCOMPARE(doc.facesLeftAlone(), 0);
    QCOMPARE(doc.faceLabels(), free);
    doc.undoStack()->undo();
    doc.setLabelLocked(sa, false);
    doc.setLabelLocked(sb, false);
    const int loser = aToB >= bToA ? sa : sb;
    doc.setLabelLocked(loser, true);
    const int moved = doc.smoothBoundary(sa, sb);
    QCOMPARE(moved, loser == sa ? bToA : aToB);
    QCOMPARE(doc.facesLeftAlone(), loser == sa ? aToB : bToA);
    for (std::size_t f = 0; f < before.size(); ++f) QCOMPARE(doc.faceLabels()[f], before[f] == loser ? loser : free[f]);
  }

  // Hidden labels: their faces are left alone like a locked label's, painting with one is refused
  // (naming it), the state follows the label by name when ids shift, Show all labels clears every
  // hidden state but no lock, and Show only hides all labels but one.
  void hiddenLabelsAreLeftAloneAndCannotBePainted() {
    LabelDocument doc;
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()));
    const int a = doc.addLabel("a"), b = doc.addLabel("b"), c = doc.addLabel("c");
    doc.paintFaces({0, 1}, a);
    doc.paintFaces({2}, c);
    QSignalSpy states(&doc, &LabelDocument::labelStatesChanged);
    doc.setLabelHidden(a, true);
    doc.setLabelLocked(b, true);
    QCOMPARE(states.count(), 2);
    QCOMPARE(doc.hiddenLabels(), (std::vector<char>{1, 0, 0}));
    QVERIFY(doc.isLabelHidden(a) && !doc.isLabelLocked(a) && doc.isLabelLocked(b) && !doc.isLabelHidden(b));
    QCOMPARE(doc.paintFaces({0, 1, 2, 3}, c), 1);  // face 3; 0 and 1 are hidden, 2 is c already
    QCOMPARE(doc.facesLeftAlone(), 2);
    try {
      doc.paintFaces({4}, a);
      QFAIL("painting with a hidden label was accepted");
    } catch (const InvalidInput& e) {
      QVERIFY2(QString(e.what()).contains("a is hidden"), e.what());
    }
    QCOMPARE(doc.faceLabels()[4], kUnlabelled);
    doc.deleteLabel(b);  // a keeps id 0, c moves to 1
    QCOMPARE(doc.hiddenLabels(), (std::vector<char>{1, 0}));
    doc.undoStack()->undo();
    QVERIFY(doc.isLabelHidden(a) && doc.isLabelLocked(b) && !doc.isLabelHidden(c));
    doc.showAllLabels();
    QVERIFY(!doc.isLabelHidden(a) && doc.isLabelLocked(b));
    QCOMPARE(doc.hiddenLabels(), (std::vector<char>{0, 0, 0}));
    const int before = states.count();
    doc.showAllLabels();  // nothing hidden: no signal
    QCOMPARE(states.count(), before);
    doc.showOnlyLabel(c);  // every other label hidden, locks untouched
    QCOMPARE(doc.hiddenLabels(), (std::vector<char>{1, 1, 0}));
    QVERIFY(doc.isLabelLocked(b));
    doc.showOnlyLabel(9);  // no such label: nothing
    QCOMPARE(doc.hiddenLabels(), (std::vector<char>{1, 1, 0}));
  }

  // Remove small pieces: a speck of b and a hole inside a, a speck of c inside b (one face each, 0.3% of
  // the area) go back to the label around them as one undo step; the preview changes nothing; a locked
  // label keeps its speck and a hidden label is not taken.
  void smallPiecesJoinThePartAroundThemAsOneStep() {
    LabelDocument doc;
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()));
    const int a = doc.addLabel("a"), b = doc.addLabel("b"), c = doc.addLabel("c");
    std::vector<int> top, bottom;
    for (int f = 0; f < sphere->numFaces(); ++f) (sphere->faceCentroids()(f, 2) > 0.0 ? top : bottom).push_back(f);
    doc.paintFaces(top, a);
    doc.paintFaces(bottom, b);
    const std::vector<int> clean = doc.faceLabels();
    // Faces whose three neighbours are all in their half and more than one ring from the equator.
    const FaceAdjacency& adj = sphere->adjacency();
    const auto deepIn = [&](int f) { return std::abs(sphere->faceCentroids()(f, 2)) > 0.5 && adj.degree(f) == 3; };
    std::vector<int> specks;
    for (int f = 0; f < sphere->numFaces() && specks.size() < 3; ++f) {
      if (!deepIn(f)) continue;
      bool apart = true;  // not next to another speck
      for (int k = adj.offsets[f]; k < adj.offsets[f + 1]; ++k)
        for (int s : specks) apart = apart && adj.neighbours[k] != s;
      for (int s : specks) apart = apart && s != f;
      if (apart && (specks.size() < 2 ? clean[f] == a : clean[f] == b)) specks.push_back(f);
    }
    QCOMPARE(specks.size(), std::size_t(3));
    doc.paintFaces({specks[0]}, b);
    doc.paintFaces({specks[1]}, kUnlabelled);
    doc.paintFaces({specks[2]}, c);
    const std::vector<int> specked = doc.faceLabels();
    const int steps = doc.undoStack()->count();
    const SmallPieceResult preview = doc.previewSmallPieces(0.02, true);
    QCOMPARE(doc.faceLabels(), specked);
    QCOMPARE(doc.undoStack()->count(), steps);
    QCOMPARE(preview.changedFaces, 3);
    QCOMPARE(preview.piecesRemoved, 3);
    const SmallPieceResult r = doc.removeSmallPieces(0.02, true);
    QCOMPARE(r.changedFaces, 3);
    QCOMPARE(doc.faceLabels(), clean);
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    QCOMPARE(doc.undoStack()->undoText(), QString("Remove small pieces"));
    doc.undoStack()->undo();
    QCOMPARE(doc.faceLabels(), specked);
    // Without filling holes the unlabelled face stays.
    QCOMPARE(doc.removeSmallPieces(0.02, false).changedFaces, 2);
    QCOMPARE(doc.faceLabels()[specks[1]], kUnlabelled);
    doc.undoStack()->undo();
    // c locked: its speck stays; b hidden: the speck of b stays and the hole inside a still fills.
    doc.setLabelLocked(c, true);
    doc.setLabelHidden(b, true);
    const SmallPieceResult held = doc.removeSmallPieces(0.02, true);
    QCOMPARE(held.changedFaces, 1);
    QCOMPARE(doc.faceLabels()[specks[0]], b);
    QCOMPARE(doc.faceLabels()[specks[1]], a);
    QCOMPARE(doc.faceLabels()[specks[2]], c);
    QCOMPARE(held.smallPiecesLeft, 2);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.previewSmallPieces(1.5, true));
  }

  void strokeMergesIntoOneStep() {
    LabelDocument doc;
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()));
    doc.addLabel("a");
    doc.addLabel("b");
    doc.paintFaces({10, 11}, 1);
    const std::vector<int> before = doc.faceLabels();
    const int count = doc.undoStack()->count();
    doc.beginStroke();
    doc.paintFaces({10, 12, 13}, 0);
    doc.paintFaces({12, 14}, 1);  // 12 painted twice in one stroke
    doc.paintFaces({11}, kUnlabelled);
    doc.endStroke();
    QCOMPARE(doc.undoStack()->count(), count + 1);
    QCOMPARE(doc.faceLabels()[12], 1);
    QCOMPARE(doc.faceLabels()[11], kUnlabelled);
    doc.undoStack()->undo();
    QCOMPARE(doc.faceLabels(), before);
    // A new stroke is a new step.
    doc.beginStroke();
    doc.paintFaces({20}, 0);
    doc.endStroke();
    doc.paintFaces({21}, 0);
    QCOMPARE(doc.undoStack()->count(), count + 2);
  }

  void paletteEdits() {
    LabelDocument doc;
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()));
    const int a = doc.addLabel("a"), b = doc.addLabel("b"), c = doc.addLabel("c");
    QCOMPARE(std::vector<int>({a, b, c}), std::vector<int>({0, 1, 2}));
    doc.paintFaces({0, 1}, a);
    doc.paintFaces({2, 3}, b);
    doc.paintFaces({4, 5}, c);
    const Labeling before = doc.labeling();
    doc.renameLabel(b, "body");
    QCOMPARE(doc.labeling().names[1], std::string("body"));
    doc.recolourLabel(b, Rgb{1, 2, 3});
    QCOMPARE(doc.labeling().colours[1], (Rgb{1, 2, 3}));
    doc.mergeLabels(a, c);  // a's faces -> c; c shifts from id 2 to id 1
    QCOMPARE(doc.labeling().numLabels(), 2);
    QCOMPARE(doc.labeling().names[1], std::string("c"));
    QCOMPARE(doc.faceLabels()[0], 1);
    QCOMPARE(doc.faceLabels()[4], 1);
    QCOMPARE(doc.faceLabels()[2], 0);
    doc.deleteLabel(0);  // body's faces -> unlabelled
    QCOMPARE(doc.faceLabels()[2], kUnlabelled);
    QCOMPARE(doc.faceLabels()[0], 0);
    for (int i = 0; i < 4; ++i) doc.undoStack()->undo();
    QCOMPARE(doc.labeling().names, before.names);
    QCOMPARE(doc.labeling().colours, before.colours);
    QCOMPARE(doc.faceLabels(), before.faceLabels);
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.mergeLabels(0, 0));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.deleteLabel(7));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.paintFaces({0}, 9));
    QVERIFY_THROWS_EXCEPTION(InvalidInput, doc.paintFaces({100000}, 0));
  }

  void saveReloadByteIdentical_data() {
    QTest::addColumn<QString>("ext");
    QTest::newRow("json") << "json";
    QTest::newRow("seg") << "seg";
    QTest::newRow("ply") << "ply";
  }
  void saveReloadByteIdentical() {
    QFETCH(QString, ext);
    if (ext == "ply") {
      try {
        writeMeshToString(*sphere, MeshFormat::Ply);
      } catch (const IoError& e) {
        QSKIP(qPrintable(QString("core PLY writer unavailable: %1").arg(e.what())));
      }
    }
    LabelDocument doc;
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()), meshPath);
    doc.addLabel("head");
    doc.addLabel("tail");
    std::vector<int> half, rest;
    for (int f = 0; f < sphere->numFaces(); ++f) (sphere->faceCentroids()(f, 1) > 0 ? half : rest).push_back(f);
    doc.paintFaces(half, 0);
    doc.paintFaces(std::vector<int>(rest.begin(), rest.begin() + 10), 1);
    QVERIFY(doc.isModified());
    const QString a = tmp.path() + "/a." + ext, b = tmp.path() + "/b." + ext;
    doc.saveLabels(a);
    QVERIFY(!doc.isModified());
    LabelDocument other;
    other.reset(sphere, Labeling::unlabelled(sphere->numFaces()));
    other.loadLabels(a);
    QCOMPARE(other.faceLabels(), doc.faceLabels());
    other.saveLabels(b);
    QCOMPARE(bytes(b), bytes(a));
    // Loading is one undoable step.
    other.undoStack()->undo();
    QCOMPARE(other.faceLabels(), std::vector<int>(static_cast<std::size_t>(sphere->numFaces()), kUnlabelled));
  }

  void exportPerLabel() {
    LabelDocument doc;
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()), meshPath);
    doc.addLabel("top");
    doc.addLabel("bottom");
    std::vector<int> top, bottom;
    for (int f = 0; f < sphere->numFaces(); ++f) (sphere->faceCentroids()(f, 1) > 0.2 ? top : bottom).push_back(f);
    doc.paintFaces(top, 0);
    doc.paintFaces(std::vector<int>(bottom.begin(), bottom.begin() + 40), 1);
    ExportOptions o;
    o.mode = ExportMode::PerLabel;
    o.format = MeshFormat::Off;
    const auto files = doc.exportMesh(tmp.path() + "/export", o);
    QCOMPARE(static_cast<int>(files.size()), 3);  // top, bottom, unlabelled
    int faces = 0;
    for (const auto& f : files) faces += readMesh(f).numFaces();
    QCOMPARE(faces, sphere->numFaces());
  }

  void loadRejectsBadFiles() {
    LabelDocument doc;
    doc.reset(sphere, Labeling::unlabelled(sphere->numFaces()));
    const QString bad = tmp.path() + "/bad.seg";
    writeTextFileAtomically(bad.toStdString(), "1\n2\n");  // 2 labels for 320 faces
    QVERIFY_THROWS_EXCEPTION(IoError, doc.loadLabels(bad));
    QCOMPARE(doc.undoStack()->count(), 0);
    QVERIFY_THROWS_EXCEPTION(IoError, doc.openMesh(tmp.path() + "/missing.off"));
    QVERIFY(doc.hasMesh());  // unchanged
    // A point cloud (vertices, no faces) has nothing to label: refused, naming the file.
    const QString cloud = tmp.path() + "/cloud.off";
    writeTextFileAtomically(cloud.toStdString(), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
    try {
      doc.openMesh(cloud);
      QFAIL("a mesh without faces was opened");
    } catch (const IoError& e) {
      QVERIFY2(QString(e.what()).contains("cloud.off") && QString(e.what()).contains("no faces"), e.what());
    }
    QCOMPARE(doc.mesh(), sphere);  // unchanged
  }

  void autosaveAndRecover() {
    LabelDocument doc;
    doc.openMesh(meshPath);
    doc.discardRecovery();
    QVERIFY(!doc.autosave());  // nothing to save
    doc.addLabel("x");
    doc.paintFaces({7, 8, 9}, 0);
    QVERIFY(doc.autosave());
    QVERIFY(QFileInfo::exists(doc.autosavePath()));
    QVERIFY(!doc.autosave());  // no new edits
    const std::vector<int> labels = doc.faceLabels();
    LabelDocument next;  // a new session
    next.openMesh(meshPath);
    QVERIFY(next.hasRecovery());
    next.recover();
    QCOMPARE(next.faceLabels(), labels);
    QCOMPARE(next.labeling().names, std::vector<std::string>{"x"});
    QVERIFY(next.isModified());
    next.saveLabels(tmp.path() + "/sphere.json");
    QVERIFY(!QFileInfo::exists(next.autosavePath()));  // a real save removes the side file
    LabelDocument third;
    third.openMesh(meshPath);  // now finds sphere.json by name
    QCOMPARE(third.faceLabels(), labels);
    QVERIFY(!third.hasRecovery());
  }

  void autosaveOfReadOnlyFolderGoesToAppData() {
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir ro;
    const QString mesh = ro.path() + "/ro.off";
    writeMesh(mesh.toStdString(), *sphere);
    QFile::setPermissions(ro.path(), QFile::ReadOwner | QFile::ExeOwner);
    if (QFileInfo(ro.path()).isWritable()) {
      QFile::setPermissions(ro.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
      QSKIP("running as a user who can write read-only folders (root)");
    }
    LabelDocument doc;
    doc.openMesh(mesh);
    QVERIFY(!doc.autosavePath().startsWith(ro.path()));
    doc.addLabel("x");
    doc.paintFaces({1}, 0);
    QVERIFY(doc.autosave());
    QVERIFY(QFileInfo::exists(doc.autosavePath()));
    doc.discardRecovery();
    QFile::setPermissions(ro.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
  }

  void opensRealLabelledMesh() {
    PARTSCOPE_REQUIRE_SHARED_DATA();
    LabelDocument doc;
    doc.openMesh(QString::fromStdString((test::sharedData() / "labeledDb/Octopus/125.off").string()));
    QVERIFY(doc.labelPath().endsWith("125_labels.txt"));
    QVERIFY(doc.labeling().numLabels() >= 2);
    int labelled = 0;
    for (int l : doc.faceLabels()) labelled += l >= 0;
    QVERIFY(labelled > doc.mesh()->numFaces() / 2);
  }
};

QTEST_GUILESS_MAIN(TestLabelDocument)
#include "test_label_document.moc"
