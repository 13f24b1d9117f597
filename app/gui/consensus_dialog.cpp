#include "consensus_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "output_folder.h"

namespace partscope::app {

namespace {
const char* kMatching =
    "Labels are matched by name, or by overlap when the names are ids such as 0, 1 or part0 or mostly differ. A face "
    "where no label gets enough votes is disputed.";
}

ConsensusDialog::ConsensusDialog(const QString& meshName, bool openLabelled, const QString& startFolder,
                                 QWidget* parent)
    : QDialog(parent), m_folder(startFolder) {
  setObjectName("consensusDialog");
  setWindowTitle(tr("Consensus of label files of %1").arg(meshName));
  build(
      tr("Each face takes the label most of the labelings give it (annotators, methods, runs). %1").arg(tr(kMatching)),
      tr("Add files..."), tr("The open labels vote too (first: their names and colours lead)"), openLabelled);
}

ConsensusDialog::ConsensusDialog(const QString& shapesFolder, QWidget* parent)
    : QDialog(parent), m_folders(true), m_shapesFolder(shapesFolder), m_folder(QFileInfo(shapesFolder).absolutePath()) {
  setObjectName("folderConsensusDialog");
  setWindowTitle(tr("Consensus of label folders for %1").arg(QDir::toNativeSeparators(shapesFolder)));
  build(tr("Each face of every mesh of the folder takes the label most of the folders' label files give it (found by "
           "the mesh's name: one annotator's, method's or run's folder each). %1")
            .arg(tr(kMatching)),
        tr("Add folder..."), tr("The label files beside the meshes vote too (first: their names and colours lead)"),
        true);
}

void ConsensusDialog::build(const QString& introText, const QString& addText, const QString& includeText,
                            bool include) {
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(introText, this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  m_files = new QListWidget(this);
  m_files->setObjectName("consensusFiles");
  m_files->setSelectionMode(QAbstractItemView::ExtendedSelection);
  layout->addWidget(m_files);
  auto* row = new QHBoxLayout;
  auto* add = new QPushButton(addText, this);
  add->setObjectName("consensusAdd");
  auto* remove = new QPushButton(tr("Remove"), this);
  remove->setObjectName("consensusRemove");
  row->addWidget(add);
  row->addWidget(remove);
  row->addStretch();
  layout->addLayout(row);
  auto* form = new QFormLayout;
  m_includeOpen = new QCheckBox(includeText, this);
  m_includeOpen->setObjectName("consensusIncludeOpen");
  m_includeOpen->setChecked(include);
  form->addRow(m_includeOpen);
  m_minVotes = new QSpinBox(this);
  m_minVotes->setObjectName("consensusMinVotes");
  m_minVotes->setRange(0, 99);
  m_minVotes->setSpecialValueText(tr("a majority"));
  form->addRow(tr("Votes a label needs:"), m_minVotes);
  m_fill = new QCheckBox(tr("Disputed faces take the nearest agreed label along the surface"), this);
  m_fill->setObjectName("consensusFill");
  form->addRow(m_fill);
  if (m_folders) {
    m_output = new QLineEdit(m_shapesFolder + "_consensus", this);
    m_output->setObjectName("consensusOutput");
    form->addRow(tr("Write the results to:"), m_output);
  }
  layout->addLayout(form);
  m_problem = new QLabel(this);
  m_problem->setObjectName("consensusProblem");
  m_problem->setWordWrap(true);
  layout->addWidget(m_problem);
  m_summary = new QLabel(this);
  m_summary->setObjectName("consensusSummary");
  layout->addWidget(m_summary);
  m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  layout->addWidget(m_buttons);
  connect(m_buttons, &QDialogButtonBox::accepted, this, &ConsensusDialog::accept);
  connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(add, &QPushButton::clicked, this, [this] {
    QStringList picked;
    if (m_folders) {
      const QString dir = QFileDialog::getExistingDirectory(this, tr("A folder of label files"), m_folder);
      if (!dir.isEmpty()) picked << dir;
    } else {
      picked = QFileDialog::getOpenFileNames(this, tr("Label files of this mesh"), m_folder,
                                             tr("Labels (*.json *.seg *.txt *.ply);;All files (*)"));
    }
    if (!picked.isEmpty()) m_folder = m_folders ? picked.front() : QFileInfo(picked.front()).absolutePath();
    addFiles(picked);
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    qDeleteAll(m_files->selectedItems());
    update();
  });
  connect(m_includeOpen, &QCheckBox::toggled, this, [this] { update(); });
  update();
}

QStringList ConsensusDialog::files() const {
  QStringList out;
  for (int i = 0; i < m_files->count(); ++i) out << m_files->item(i)->data(Qt::UserRole).toString();
  return out;
}

bool ConsensusDialog::includeOpen() const { return m_includeOpen->isChecked(); }

LabelConsensusOptions ConsensusDialog::options() const {
  LabelConsensusOptions o;
  o.minVotes = m_minVotes->value();
  o.fillDisputed = m_fill->isChecked();
  return o;
}

QString ConsensusDialog::outputFolder() const { return m_output ? m_output->text().trimmed() : QString(); }

QString ConsensusDialog::problemText() const { return m_problem->text(); }

void ConsensusDialog::addFiles(const QStringList& picked) {
  const QStringList listed = files();
  for (const QString& f : picked) {
    if (listed.contains(f)) continue;
    auto* item = new QListWidgetItem(QDir::toNativeSeparators(f), m_files);
    item->setData(Qt::UserRole, f);
  }
  update();
}

void ConsensusDialog::accept() {
  QString problem;
  if (m_folders) {
    problem = outputFolderProblem(m_shapesFolder, {}, outputFolder(), tr("consensus"));
    for (const QString& f : files())
      if (problem.isEmpty()) problem = outputFolderProblem(m_shapesFolder, f, outputFolder(), tr("consensus"));
  }
  m_problem->setText(problem);
  if (problem.isEmpty()) QDialog::accept();
}

void ConsensusDialog::update() {
  const int voters = m_files->count() + (m_includeOpen->isChecked() ? 1 : 0);
  m_minVotes->setMaximum(std::max(1, voters));
  m_summary->setText(voters < 2 ? (m_folders ? tr("Add folders: a consensus needs two or more labelings.")
                                             : tr("Add label files: a consensus needs two or more labelings."))
                                : tr("%n labelings vote; a majority is %1.", nullptr, voters).arg(voters / 2 + 1));
  m_buttons->button(QDialogButtonBox::Ok)->setEnabled(voters >= 2);
}

}  // namespace partscope::app
