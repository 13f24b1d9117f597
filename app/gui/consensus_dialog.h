#pragma once
// The consensus dialogs: which labelings vote, how many votes a label needs and whether disputed faces take the
// nearest agreed label. Files: File > Load the consensus of label files (label files of the open mesh, added from
// any folders, the open labels voting first when ticked; the vote is LabelDocument::loadConsensus). Folders: Tools >
// Consensus of label folders (folders of label files for the meshes of the open folder, the label files beside the
// meshes voting first when ticked, into an output folder; the vote is MainWindow::consensusOfFolders).
#include <QDialog>
#include <QStringList>

#include "eval/label_consensus.h"

class QCheckBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QSpinBox;

namespace partscope::app {

class ConsensusDialog : public QDialog {
  Q_OBJECT
 public:
  // Files mode. openLabelled: the open mesh has labelled faces (then "the open labels vote too" starts ticked).
  ConsensusDialog(const QString& meshName, bool openLabelled, const QString& startFolder, QWidget* parent = nullptr);
  // Folders mode, for the meshes of shapesFolder; the output folder starts as <shapesFolder>_consensus.
  explicit ConsensusDialog(const QString& shapesFolder, QWidget* parent = nullptr);

  QStringList files() const;  // the files or folders listed, in order
  bool includeOpen() const;   // the open labels / the label files beside the meshes vote first
  LabelConsensusOptions options() const;
  QString outputFolder() const;  // folders mode
  // Adds files or folders to the list (the Add button asks for them); one already listed is not added twice.
  void addFiles(const QStringList& files);
  QLineEdit* outputBox() const { return m_output; }
  QString problemText() const;  // why OK did not accept the output folder (folders mode)
  void accept() override;

 private:
  void build(const QString& intro, const QString& addText, const QString& includeText, bool include);
  void update();
  bool m_folders = false;
  QString m_shapesFolder;
  QListWidget* m_files = nullptr;
  QCheckBox* m_includeOpen = nullptr;
  QSpinBox* m_minVotes = nullptr;
  QCheckBox* m_fill = nullptr;
  QLineEdit* m_output = nullptr;
  QLabel* m_problem = nullptr;
  QLabel* m_summary = nullptr;
  QDialogButtonBox* m_buttons = nullptr;
  QString m_folder;
};

}  // namespace partscope::app
