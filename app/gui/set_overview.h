#pragma once
// Set overview: every shape of a folder as a thumbnail in the colours of its labels (its own label
// files, or a method's output folder such as a co-segmentation), to review a whole set at a glance:
// are the part classes consistent across the shapes, which shape went wrong. A contact sheet is
// the same as one PNG: a grid of the thumbnails, each with its name, and a legend of the labels.
// GUI thread only (the thumbnails are rendered with one reused, off-screen MeshView).
#include <QDialog>
#include <QImage>
#include <QString>
#include <functional>
#include <string>
#include <vector>

#include "mesh/shape_set.h"
#include "util/run_control.h"

class QListWidget;
class QListWidgetItem;
class QPushButton;
class QSpinBox;
class QCheckBox;
class QComboBox;
class QLineEdit;
class QHBoxLayout;

namespace partscope::app {

struct OverviewTile {
  QString name;         // file stem
  QString meshPath;     // to open it
  QString note;         // empty, or why it has no labels or no picture (names the file)
  QString detail;       // shown under the name when there is no note: e.g. the agreement with the truth
  double score = -1.0;  // the agreement with the truth in [0, 1] (matchTruth), or -1
  QImage image;         // tileSize x tileSize; blank with the note drawn in when the mesh could not be read
  bool labelled = false;
};

struct OverviewSheet {
  std::vector<OverviewTile> tiles;      // in the set's order
  std::vector<std::string> vocabulary;  // label names of the set
  std::vector<Rgb> colours;             // their colours (the vocabulary's)
  QString labelsSource;                 // where the labels came from, for titles
};

// What an overview shows, loaded (worker-safe, no GUI): the shapes of folder with the label files beside
// them (labelsFolder empty), or with the files of the same names in labelsFolder (a method's result).
// matchTruth (with labelsFolder): the result in the colours of the label files beside the meshes, each
// result label renamed to its matched part (eq. 4.12, one matching for the set, as eval labels), and
// each shape's agreement in details. Throws IoError (not a folder), InvalidInput (matchTruth without
// label files beside the meshes).
struct OverviewInput {
  ShapeSet set;
  std::vector<double> scores;  // per shape of set: agreement in [0, 1], or -1 (may be empty)
  std::vector<QString> notes;  // per shape: a problem to show instead (may be empty)
  QString source;              // where the labels come from, for titles
};
OverviewInput loadOverviewInput(const QString& folder, const QString& labelsFolder, bool matchTruth,
                                const RunControl& control = {});
// renderOverview of input.set, with its scores (as details "62.3%"), notes and source.
OverviewSheet renderOverviewInput(OverviewInput input, int tileSize);

// Renders every shape of `set` (moved from) into a tileSize x tileSize thumbnail: label colours of
// the set's vocabulary (unlabelled faces grey), plain shading for a shape without labels, a blank
// tile with the reason for a shape that could not be read. progress(i, n) is called before shape
// i; returning false stops (the tiles so far are returned). Pre: tileSize in [32, 2048]. Throws
// InvalidInput.
OverviewSheet renderOverview(ShapeSet set, int tileSize, const std::function<bool(int, int)>& progress = {});

// The contact sheet: `columns` tiles a row, each with its name (and note) under it, then a legend
// of the label colours. Pre: columns >= 1 (fewer tiles: one row).
QImage composeContactSheet(const OverviewSheet& sheet, int columns);

// Non-modal window: the thumbnails in a grid with their names; double-click (or Enter) on one asks
// to open it (openShape), "Save contact sheet..." writes the PNG (atomically). With a resultFolder
// (the overview shows a method's result), "Open with the result applied" (on by default) asks to
// apply that shape's result after opening it (Edit > Apply result), to fix it by hand.
class SetOverviewDialog : public QDialog {
  Q_OBJECT
 public:
  SetOverviewDialog(OverviewSheet sheet, const QString& title, const QString& resultFolder = {},
                    QWidget* parent = nullptr);
  QListWidget* list() const { return m_list; }
  QCheckBox* applyResultBox() const { return m_applyResult; }  // null without a result folder
  // Order of the thumbnails: the folder's, or the lowest agreement first (shapes without a score last).
  // The order box exists only when some shape has a score.
  QComboBox* orderBox() const { return m_order; }
  void setWorstFirst(bool on);
  const OverviewSheet& sheet() const { return m_sheet; }
  // Writes composeContactSheet(sheet, columns) to path as PNG; false when it cannot be written.
  bool saveContactSheet(const QString& path, int columns) const;
  // For a result shown in its own labels (not matched to the truth): adds "Name the parts...", which
  // asks a name for each label of the legend and an output folder (PartNamingDialog), then calls
  // requestNaming. shapesFolder = the folder of the meshes.
  void enableNaming(const QString& shapesFolder);
  QPushButton* nameButton() const { return m_nameButton; }  // null until enableNaming
  // Checks the request (some label gets a new name; the output folder is given and is neither the result
  // folder nor the shapes folder) and emits namePartsRequested; otherwise returns the reason and emits
  // nothing.
  QString requestNaming(const std::vector<std::pair<std::string, std::string>>& renames, const QString& outFolder);

 signals:
  // applyResultFrom: the result folder to apply the shape's result from after opening it, or empty.
  void openShape(const QString& meshPath, const QString& applyResultFrom);
  // Write the result's label files with these names to outFolder (renameResultFolder), then show them.
  void namePartsRequested(const QString& shapesFolder, const QString& resultFolder,
                          const std::vector<std::pair<std::string, std::string>>& renames, const QString& outFolder);

 private:
  OverviewSheet m_sheet;
  QString m_resultFolder;
  QCheckBox* m_applyResult = nullptr;
  QComboBox* m_order = nullptr;
  QListWidget* m_list;
  QSpinBox* m_columns;
  QHBoxLayout* m_buttons = nullptr;
  QPushButton* m_nameButton = nullptr;
  QString m_shapesFolder;
};

// "Name the parts": one line per label of a result (its colour, its current name, a new name) and the
// output folder for the renamed label files (default: <result folder>_named beside it).
class PartNamingDialog : public QDialog {
  Q_OBJECT
 public:
  PartNamingDialog(const std::vector<std::string>& names, const std::vector<Rgb>& colours, const QString& resultFolder,
                   QWidget* parent = nullptr);
  QLineEdit* nameEdit(int k) const { return m_edits.at(static_cast<std::size_t>(k)); }
  QLineEdit* outputEdit() const { return m_output; }
  // OLD -> NEW for every label whose edited name (trimmed) is not empty and differs from its name.
  std::vector<std::pair<std::string, std::string>> renames() const;
  QString outputFolder() const;

 private:
  std::vector<std::string> m_names;
  std::vector<QLineEdit*> m_edits;
  QLineEdit* m_output;
};

// partscope --contact-sheet OUT.png FOLDER [--labels-from DIR [--match-truth]] [--columns N] [--tile PX]: loads the
// folder's shapes (labels beside them, or by name from labelsFolder), writes the sheet, prints what
// it wrote and each shape's note. Returns the exit status (0, or 1 with the reason on stderr).
int runContactSheet(const QString& folder, const QString& labelsFolder, bool matchTruth, const QString& out,
                    int columns, int tile);

// Writes img to path as PNG through a temporary file and a rename (nothing half-written).
bool savePngAtomically(const QImage& img, const QString& path);

}  // namespace partscope::app
