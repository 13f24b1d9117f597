#pragma once
// File > Load the consensus of label files: which label files of the open mesh vote (added from any folders,
// one annotator's or method's each), whether the open labels vote first, how many votes a label needs and
// whether disputed faces take the nearest agreed label. The vote itself is LabelDocument::loadConsensus.
#include <QDialog>
#include <QStringList>

#include "eval/label_consensus.h"

class QCheckBox;
class QDialogButtonBox;
class QLabel;
class QListWidget;
class QSpinBox;

namespace partscope::app {

class ConsensusDialog : public QDialog {
  Q_OBJECT
 public:
  // openLabelled: the open mesh has labelled faces (then "the open labels vote first" starts ticked).
  ConsensusDialog(const QString& meshName, bool openLabelled, const QString& startFolder, QWidget* parent = nullptr);

  QStringList files() const;
  bool includeOpen() const;
  LabelConsensusOptions options() const;
  // Adds files to the list (the Add files button asks for them); a file already listed is not added twice.
  void addFiles(const QStringList& files);

 private:
  void update();
  QListWidget* m_files;
  QCheckBox* m_includeOpen;
  QSpinBox* m_minVotes;
  QCheckBox* m_fill;
  QLabel* m_summary;
  QDialogButtonBox* m_buttons;
  QString m_folder;
};

}  // namespace partscope::app
