#include "small_pieces_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "output_folder.h"
#include "util/errors.h"

namespace partscope::app {

namespace {

// The share spin box of both dialogs: a percentage of the surface (of each shape's, for a folder).
void setUpShareBox(QDoubleSpinBox* box, double percent) {
  box->setRange(0.01, 20.0);
  box->setDecimals(2);
  box->setSingleStep(0.1);
  box->setSuffix(QObject::tr(" % of the surface"));
  box->setValue(percent);
  box->setToolTip(
      QObject::tr("A piece (faces of one label joined by edges) smaller than this takes the label it shares "
                  "the longest boundary with"));
}

}  // namespace

SmallPiecesDialog::SmallPiecesDialog(Preview preview, double meshArea, double percent, bool fillHoles, QWidget* parent)
    : QDialog(parent),
      m_preview(std::move(preview)),
      m_meshArea(meshArea),
      m_share(new QDoubleSpinBox(this)),
      m_fillHoles(new QCheckBox(tr("Fill small unlabelled holes"), this)),
      m_summary(new QLabel(this)),
      m_delay(new QTimer(this)) {
  setWindowTitle(tr("Remove small pieces"));
  setObjectName("smallPiecesDialog");
  m_share->setObjectName("smallPiecesShare");
  m_fillHoles->setObjectName("smallPiecesFillHoles");
  m_summary->setObjectName("smallPiecesPreview");
  setUpShareBox(m_share, percent);
  m_fillHoles->setChecked(fillHoles);
  m_fillHoles->setToolTip(tr("Small pieces of unlabelled faces take the label around them too"));
  m_summary->setWordWrap(true);
  m_summary->setMinimumWidth(380);
  auto* form = new QFormLayout;
  form->addRow(tr("Pieces smaller than:"), m_share);
  form->addRow(QString(), m_fillHoles);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(new QLabel(tr("Locked and hidden labels keep their pieces; no piece takes a hidden label. "
                                  "Labelled faces never become unlabelled."),
                               this));
  layout->addWidget(m_summary);
  layout->addWidget(buttons);
  // The preview is a full pass over the mesh (measured in docs/RESULTS.md): run it once the value
  // stops changing, not on every step of the spin box.
  m_delay->setSingleShot(true);
  m_delay->setInterval(150);
  connect(m_delay, &QTimer::timeout, this, &SmallPiecesDialog::updatePreview);
  connect(m_share, &QDoubleSpinBox::valueChanged, m_delay, qOverload<>(&QTimer::start));
  connect(m_fillHoles, &QCheckBox::toggled, m_delay, qOverload<>(&QTimer::start));
  updatePreview();
}

double SmallPiecesDialog::percent() const { return m_share->value(); }
bool SmallPiecesDialog::fillHoles() const { return m_fillHoles->isChecked(); }
QString SmallPiecesDialog::previewText() const { return m_summary->text(); }

void SmallPiecesDialog::updatePreview() {
  m_delay->stop();
  try {
    const SmallPieceResult r = m_preview(percent() / 100.0, fillHoles());
    m_summary->setText(describe(r, m_meshArea, false));
  } catch (const Error& e) {
    m_summary->setText(QString::fromStdString(e.what()));
  }
}

QString SmallPiecesDialog::describe(const SmallPieceResult& r, double meshArea, bool done) {
  const auto count = [](int n, const char* one, const char* many) {
    return QStringLiteral("%1 %2").arg(n).arg(QString::fromLatin1(n == 1 ? one : many));
  };
  QString text;
  if (r.piecesRemoved == 0) {
    text = done ? tr("Remove small pieces: no piece changed") : tr("No piece would change");
  } else {
    const QString area =
        meshArea > 0.0 ? tr(", %1% of the area").arg(100.0 * r.changedArea / meshArea, 0, 'f', 2) : QString();
    text = (done ? tr("Remove small pieces: %1 took the label around them") : tr("%1 would take the label around them"))
               .arg(count(r.piecesRemoved, "piece", "pieces")) +
           tr(" (%1%2); %3 %4")
               .arg(count(r.changedFaces, "face", "faces"), area, count(r.piecesAfter, "piece", "pieces"),
                    done ? tr("now") : tr("after"));
  }
  if (r.smallPiecesLeft > 0)
    text += tr("; %1 (locked, hidden, unlabelled, or without a labelled neighbour)")
                .arg(count(r.smallPiecesLeft, "small piece stays", "small pieces stay"));
  return text;
}

FolderSmallPiecesDialog::FolderSmallPiecesDialog(const QString& shapesFolder, const QString& resultFolder,
                                                 double percent, bool fillHoles, QWidget* parent)
    : QDialog(parent),
      m_shapesFolder(shapesFolder),
      m_resultFolder(resultFolder),
      m_source(new QComboBox(this)),
      m_share(new QDoubleSpinBox(this)),
      m_fillHoles(new QCheckBox(tr("Fill small unlabelled holes"), this)),
      m_output(new QLineEdit(this)),
      m_problem(new QLabel(this)) {
  setWindowTitle(tr("Remove small pieces in every shape"));
  setObjectName("folderSmallPiecesDialog");
  m_source->addItem(tr("The label files beside the meshes"));
  if (!resultFolder.isEmpty()) {
    m_source->addItem(tr("The last result (%1)").arg(QDir::toNativeSeparators(resultFolder)));
    m_source->setCurrentIndex(1);
  }
  setUpShareBox(m_share, percent);
  m_fillHoles->setChecked(fillHoles);
  m_suggested = defaultOutput();
  m_output->setText(m_suggested);
  m_output->setMinimumWidth(380);
  // A new source brings its own default output, unless the user typed one.
  connect(m_source, &QComboBox::currentIndexChanged, this, [this] {
    if (m_output->text() == m_suggested) m_output->setText(defaultOutput());
    m_suggested = defaultOutput();
  });
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder for the cleaned label files"),
                                                          QFileInfo(m_output->text()).absolutePath());
    if (!dir.isEmpty()) m_output->setText(dir);
  });
  auto* outputRow = new QHBoxLayout;
  outputRow->addWidget(m_output, 1);
  outputRow->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("Labels:"), m_source);
  form->addRow(tr("Pieces smaller than:"), m_share);
  form->addRow(QString(), m_fillHoles);
  form->addRow(tr("Write into:"), outputRow);
  m_problem->setWordWrap(true);
  m_problem->setStyleSheet("color: #b00020");
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* intro = new QLabel(tr("Every shape of %1 with a label file: each piece smaller than the share of its "
                              "shape's surface takes the label around it. The cleaned files go to a new "
                              "folder (<name>.json) and become the last result; the labels read stay as they "
                              "are.")
                               .arg(QDir::toNativeSeparators(shapesFolder)),
                           this);
  intro->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(intro);
  layout->addLayout(form);
  layout->addWidget(m_problem);
  layout->addWidget(buttons);
}

QString FolderSmallPiecesDialog::labelsFolder() const {
  return m_source->currentIndex() == 1 ? m_resultFolder : QString();
}
QString FolderSmallPiecesDialog::outputFolder() const { return m_output->text().trimmed(); }
double FolderSmallPiecesDialog::percent() const { return m_share->value(); }
bool FolderSmallPiecesDialog::fillHoles() const { return m_fillHoles->isChecked(); }
QString FolderSmallPiecesDialog::problemText() const { return m_problem->text(); }

QString FolderSmallPiecesDialog::defaultOutput() const {
  QString from = labelsFolder().isEmpty() ? m_shapesFolder : labelsFolder();
  while (from.size() > 1 && (from.endsWith('/') || from.endsWith('\\'))) from.chop(1);
  return from + "_clean";
}

void FolderSmallPiecesDialog::accept() {
  const QString problem = outputFolderProblem(m_shapesFolder, labelsFolder(), outputFolder(), tr("cleaned"));
  m_problem->setText(problem);
  if (problem.isEmpty()) QDialog::accept();
}

}  // namespace partscope::app
