#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <algorithm>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <chrono>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QSpinBox>

#include "dataset_model.h"
#include "job_runner.h"
#include "label_document.h"
#include "main_window_internal.h"
#include "eval/result_folder.h"
#include "methods/coseg/coseg.h"
#include "methods/coseg/coseg_output.h"
#include "methods/supervised/supervised.h"
#include "methods/supervised/train_folders.h"
#include "mesh/labels.h"
#include "mesh/shape_set.h"
#include "set_overview.h"
#include "coseg_sweep_dialog.h"
#include "mesh_view.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope::app {

// MainWindow: the pipelines run from the GUI (supervised training and labelling, co-segmentation,
// the set overview, naming and applying a co-segmentation result). The rest: main_window.cpp.

using detail::reportedResult;
using detail::reportedWork;
using detail::skippedText;
using detail::userCacheFolder;

namespace {
// The shapes of a Co-segment dataset run (worker thread), never written into their own folder. Label
// files are needed only as guided examples; otherwise they are only compared with, so an unreadable one
// does not keep its shape out. Throws InvalidInput (out is the folder, no meshes), IoError (not a folder).
ShapeSet loadCosegFolder(const std::filesystem::path& folder, const std::filesystem::path& out, bool guided,
                         const RunControl& control) {
  requireOutputOutsideFolder(folder, out, "co-segment dataset");
  ShapeSetOptions so;
  so.badLabelsSkipShape = guided;
  ShapeSet set = loadShapeSet(folder, so, control);
  if (set.shapes.empty()) throw InvalidInput("no mesh files in " + folder.string());
  return set;
}
}  // namespace

void MainWindow::labelWithModel(const QString& modelPath) {
  if (!m_doc->hasMesh()) {
    m_statusText->setText(tr("Label with model: open a mesh first"));
    return;
  }
  std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  const std::filesystem::path path(modelPath.toStdU16String());
  struct Result {
    SupervisedModel model;
    std::vector<int> labels;
  };
  m_jobs->start(
      QStringLiteral("label with model"),
      [mesh, path](const RunControl& c) {
        auto r = std::make_shared<Result>();
        r->model = readSupervisedModel(path);  // IoError for a missing, foreign or corrupt file
        r->labels = labelMeshWithModel(r->model, *mesh, {}, c).labels;
        return std::any(std::shared_ptr<const Result>(std::move(r)));
      },
      [this, mesh, modelPath](std::any result) {
        if (m_doc->mesh() != mesh) return;  // another mesh was opened meanwhile
        const auto r = std::any_cast<std::shared_ptr<const Result>>(std::move(result));
        applyModelLabels(r->model, r->labels, tr("Label with model"));
        m_statusText->setText(
            tr("Labelled with %1 (%2 labels)").arg(QFileInfo(modelPath).fileName()).arg(r->model.labels.size()));
      });
}

void MainWindow::applyModelLabels(const SupervisedModel& model, const std::vector<int>& labels, const QString& text) {
  Labeling next = m_doc->labeling();
  std::vector<int> idOf(model.labels.size());
  for (std::size_t l = 0; l < model.labels.size(); ++l) {
    const bool existed = next.findLabel(model.labels[l]) >= 0;
    idOf[l] = next.labelId(model.labels[l]);
    if (!existed && l < model.colours.size()) next.colours[static_cast<std::size_t>(idOf[l])] = model.colours[l];
  }
  for (std::size_t f = 0; f < labels.size() && f < next.faceLabels.size(); ++f)
    next.faceLabels[f] = labels[f] >= 0 ? idOf[static_cast<std::size_t>(labels[f])] : kUnlabelled;
  m_doc->replaceLabeling(std::move(next), text);
}

bool MainWindow::labelLikeFolder() {
  namespace fs = std::filesystem;
  if (!m_doc->hasMesh() || m_doc->meshPath().isEmpty()) {
    m_statusText->setText(tr("Label like the labelled shapes: open a mesh file first"));
    return false;
  }
  const std::shared_ptr<const Mesh> mesh = m_doc->mesh();
  const fs::path meshPath(m_doc->meshPath().toStdU16String());
  const fs::path folder = meshPath.parent_path();
  // The training set's state: every label file of the folder's other meshes, with size and time.
  QString key = QString::fromStdU16String(folder.u16string());
  try {
    for (const fs::path& m : listMeshFiles(folder)) {
      if (sameFile(m, meshPath)) continue;
      if (const auto lp = findLabelFile(m)) {
        const QFileInfo info(QString::fromStdU16String(lp->u16string()));
        key += "|" + info.fileName() + ":" + QString::number(info.size()) + ":" +
               QString::number(info.lastModified().toMSecsSinceEpoch());
      }
    }
  } catch (const std::exception& e) {
    showError(tr("Label like the labelled shapes"), e);
    return false;
  }
  std::shared_ptr<const SupervisedModel> kept = key == m_likeKey ? m_likeModel : nullptr;
  FolderTrainingOptions fo;  // the defaults of `partscope-cli train` and Tools > Train model
  fo.train.descriptors.cacheDir = userCacheFolder("descriptors");
  fo.exclude = {meshPath};
  const fs::path cache = fo.train.descriptors.cacheDir;
  struct Result {
    std::shared_ptr<const SupervisedModel> model;
    std::vector<int> labels;
    int shapes = 0;  // trained on (0: the kept model)
  };
  m_statusText->setText(kept ? tr("labelling like the labelled shapes of the folder ...")
                             : tr("training on the labelled shapes of the folder, then labelling ..."));
  m_jobs->start(
      QStringLiteral("label like folder"),
      [mesh, folder, fo, cache, kept](const RunControl& c) {
        auto r = std::make_shared<Result>();
        r->model = kept;
        if (!r->model) {
          FolderTrainingResult t = trainFromFolders({folder}, fo, c);
          r->shapes = t.shapes;
          r->model = std::make_shared<const SupervisedModel>(std::move(t.trained.model));
        }
        r->labels = labelMeshWithModel(*r->model, *mesh, cache, c).labels;
        return std::any(std::shared_ptr<const Result>(std::move(r)));
      },
      [this, mesh, key](std::any result) {
        if (m_doc->mesh() != mesh) return;  // another mesh was opened meanwhile
        const auto r = std::any_cast<std::shared_ptr<const Result>>(std::move(result));
        m_likeReused = r->shapes == 0;
        m_likeModel = r->model;
        m_likeKey = key;
        applyModelLabels(*r->model, r->labels, tr("Label like the labelled shapes"));
        m_statusText->setText(
            m_likeReused ? tr("Labelled like the labelled shapes of the folder (the model trained before, %1 labels)")
                               .arg(r->model->labels.size())
                         : tr("Labelled like the %1 labelled shape(s) of the folder (%2 labels)")
                               .arg(r->shapes)
                               .arg(r->model->labels.size()));
      });
  return true;
}

void MainWindow::trainModelFromFolder(const QString& folder, const QString& modelPath) {
  namespace fs = std::filesystem;
  const fs::path dir(folder.toStdU16String()), out(modelPath.toStdU16String());
  FolderTrainingOptions fo;  // the defaults of `partscope-cli train`
  fo.train.descriptors.cacheDir = userCacheFolder("descriptors");
  m_statusText->setText(tr("training a model on the labelled shapes of %1 ...").arg(folder));
  m_jobs->start(
      QStringLiteral("train model"),
      [dir, out, fo](const RunControl& c) {
        auto r = std::make_shared<const FolderTrainingResult>(trainFromFolders({dir}, fo, c));
        c.throwIfCancelled();  // the last point where Cancel leaves nothing behind
        writeSupervisedModel(out, r->trained.model);
        return std::any(std::move(r));
      },
      [this, modelPath](std::any result) {
        const auto r = std::any_cast<std::shared_ptr<const FolderTrainingResult>>(std::move(result));
        m_lastModel = modelPath;
        const std::vector<std::string>& labels = r->trained.model.labels;
        QStringList names;
        for (const auto& n : labels) names << QString::fromStdString(n);
        QString text = tr("Model trained on %1 (%2 learn, %3 chose the weights), %4 labels (%5) in %6 s; "
                          "saved to %7")
                           .arg(r->shapes == 1 ? tr("1 shape") : tr("%1 shapes").arg(r->shapes))
                           .arg(r->learnShapes)
                           .arg(r->gridShapes)
                           .arg(labels.size())
                           .arg(names.join(QStringLiteral(", ")))
                           .arg(r->totalSeconds, 0, 'f', 1)
                           .arg(QDir::toNativeSeparators(modelPath));
        if (!r->skipped.empty()) text += tr(". Skipped %1 shapes without labels or unreadable").arg(r->skipped.size());
        m_statusText->setText(text);
        if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS")) {
          QString details;
          for (const auto& w : r->trained.warnings) details += "\n" + QString::fromStdString(w);
          for (const auto& s : r->skipped) details += "\n" + QString::fromStdString(s);
          QMessageBox::information(this, tr("Train model"),
                                   text + tr(".\n\nEdit > Label with model labels the open shape with it.") + details);
        }
      });
}

QString MainWindow::shapesFolder() const {
  QString folder = m_dataset->folder();
  if (folder.isEmpty() && m_doc->hasMesh() && !m_doc->meshPath().isEmpty())
    folder = QFileInfo(m_doc->meshPath()).absolutePath();
  return folder.isEmpty() ? m_lastDir : folder;
}

void MainWindow::trainModelCommand() {
  // The training reads the label files, so unsaved paint on the open shape would be missed.
  if (m_doc->isModified() && !qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS")) {
    const auto a = QMessageBox::question(
        this, tr("Train model"),
        tr("The labels of %1 are not saved, and the training reads the saved label files. Save them first?")
            .arg(m_doc->meshPath()),
        QMessageBox::Save | QMessageBox::Ignore | QMessageBox::Cancel);
    if (a == QMessageBox::Cancel || (a == QMessageBox::Save && !saveLabels())) return;
  }
  const QString folder =
      QFileDialog::getExistingDirectory(this, tr("Folder of labelled shapes to train on"), shapesFolder());
  if (folder.isEmpty()) return;
  const QString model = QFileDialog::getSaveFileName(this, tr("Save the trained model"),
                                                     QDir(folder).filePath(QStringLiteral("partscope.model")),
                                                     tr("PartScope models (*.model)"));
  if (model.isEmpty()) return;
  trainModelFromFolder(folder, model);
}

void MainWindow::labelFolderWithModel(const QString& modelPath, const QString& folder, const QString& outDir) {
  namespace fs = std::filesystem;
  const fs::path model(modelPath.toStdU16String()), dir(folder.toStdU16String()), out(outDir.toStdU16String());
  const fs::path cache = userCacheFolder("descriptors");
  m_statusText->setText(tr("labelling the shapes of %1 ...").arg(folder));
  m_jobs->start(
      QStringLiteral("label folder"),
      [model, dir, out, cache](const RunControl& c) {
        const SupervisedModel m = readSupervisedModel(model);  // IoError for a missing, foreign or corrupt file
        return std::any(std::make_shared<const FolderLabelingResult>(labelFolder(m, dir, out, cache, c)));
      },
      [this, outDir](std::any result) {
        const auto r = std::any_cast<std::shared_ptr<const FolderLabelingResult>>(std::move(result));
        m_cosegOut = outDir;  // Edit > Apply result reads from here now
        QStringList problems;
        for (const auto& s : r->shapes)
          if (s.status != "ok") problems << QString::fromStdString(s.meshPath.filename().string() + ": " + s.status);
        QString text = tr("Labelled %1 of %2 shapes in %3 s into %4")
                           .arg(r->labelled)
                           .arg(r->shapes.size())
                           .arg(r->seconds, 0, 'f', 1)
                           .arg(QDir::toNativeSeparators(outDir));
        if (r->scored > 0)
          text += tr("; %1% on average against the %2 label files found beside the meshes")
                      .arg(100.0 * r->meanAccuracy, 0, 'f', 1)
                      .arg(r->scored);
        if (!problems.isEmpty()) text += tr(". Not labelled: ") + problems.join(QStringLiteral("; "));
        m_statusText->setText(text);
        if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS"))
          QMessageBox::information(this, tr("Label folder with model"),
                                   text + tr(".\n\nEdit > Apply result loads the open shape's labels from there; "
                                             "View > Set overview (Ctrl+G) shows every shape's."));
      });
}

void MainWindow::labelFolderCommand() {
  const QString model =
      QFileDialog::getOpenFileName(this, tr("Model to label with"), m_lastModel.isEmpty() ? m_lastDir : m_lastModel,
                                   tr("PartScope models (*.model);;All files (*)"));
  if (model.isEmpty()) return;
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Folder of shapes to label"), shapesFolder());
  if (folder.isEmpty()) return;
  const QString out = QFileDialog::getExistingDirectory(this, tr("Output folder for the labels"), folder);
  if (out.isEmpty()) return;
  labelFolderWithModel(model, folder, out);
}

void MainWindow::startCosegmentation(const CosegRequest& request) {
  namespace fs = std::filesystem;
  const fs::path folder(request.folder.toStdU16String()), out(request.outDir.toStdU16String());
  CosegOptions o;  // the fixed defaults of docs/RESULTS.md; L and the refinement from the dialog
  o.numLabels = request.guided ? 0 : std::max(1, request.labels);  // guided: L from the examples
  o.refine = !request.initialOnly;
  o.seed = request.seed;
  o.ensembleRuns = std::max(1, request.runs);
  o.cacheFolder = userCacheFolder("coseg");
  if (!request.guided && request.labelsTo > o.numLabels) {
    m_statusText->setText(
        tr("co-segmenting %1 for L = %2..%3 ...").arg(request.folder).arg(o.numLabels).arg(request.labelsTo));
    m_jobs->start(
        QStringLiteral("co-segment"),
        [folder, out, o, to = request.labelsTo](const RunControl& c) {
          const ShapeSet set = loadCosegFolder(folder, out, false, c.sub(0.0, 0.1));
          auto sweep = std::make_shared<CosegSweepResult>(
              cosegmentLabelRange(set, o, o.numLabels, to, out, {{"folder", folder.string()}}, c.sub(0.1, 1.0)));
          return std::any(std::shared_ptr<const CosegSweepResult>(std::move(sweep)));
        },
        [this, request](std::any result) {
          const auto sweep = std::any_cast<std::shared_ptr<const CosegSweepResult>>(std::move(result));
          if (!sweep->runs.empty()) m_cosegOut = QString::fromStdString(sweep->runs.front().folder.string());
          m_cosegSummary = tr("Co-segmented %1 for L = %2..%3 into %4 (one folder per L; table: %5)")
                               .arg(QDir::toNativeSeparators(request.folder))
                               .arg(request.labels)
                               .arg(request.labelsTo)
                               .arg(QDir::toNativeSeparators(request.outDir))
                               .arg(QString::fromStdString(sweep->table.filename().string()));
          m_statusText->setText(m_cosegSummary);
          auto* dialog = new CosegSweepDialog(*sweep, request.folder, this);
          connect(dialog, &CosegSweepDialog::showOverview, this, [this](const QString& shapes, const QString& result) {
            m_cosegOut = result;  // Edit > Apply result and Set overview read this L's files now
            showSetOverview(shapes, result);
          });
          dialog->show();
          emit sweepShown(dialog);
        });
    return;
  }
  struct Result {
    CosegOutputResult written;
    int numLabels = 0, numSegments = 0, examples = 0;
    double seconds = 0.0;
    std::vector<std::string> notes;  // set-level remarks of core (L reduced, thinly spread clusters)
    // Against the folder's own label files, when it has any (not in guided mode, whose examples
    // keep their labels): eq. 4.12 with one matching for the set, as `eval coseg` reports.
    int scored = 0;
    double initialAgreement = 0.0, refinedAgreement = 0.0;
  };
  m_statusText->setText(tr("co-segmenting %1 ...").arg(request.folder));
  m_jobs->start(
      QStringLiteral("co-segment"),
      [folder, out, o, guided = request.guided](const RunControl& c) mutable {
        const auto t0 = std::chrono::steady_clock::now();
        const ShapeSet set = loadCosegFolder(folder, out, guided, c.sub(0.0, 0.1));
        if (guided) setGuidedLabels(o, set, folder);  // InvalidInput: no labelled shape in the folder
        const CosegResult r = cosegment(cosegInputs(set, guided), o, c.sub(0.1, 0.97));
        c.throwIfCancelled();  // the last point where Cancel leaves nothing behind
        auto res = std::make_shared<Result>();
        res->numLabels = r.numLabels;
        res->numSegments = r.numSegments;
        for (const CosegShapeResult& s : r.shapes) res->examples += s.example;
        res->notes = r.notes;
        if (!guided) {
          std::vector<std::size_t> idx(set.shapes.size());
          for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
          const CosegEvaluation ev = evaluateCoseg(set, idx, r);
          res->scored = static_cast<int>(ev.evaluated.size());
          res->initialAgreement = ev.initial.mean;
          res->refinedAgreement = ev.refined.mean;
        }
        res->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        res->written =
            writeCosegOutput(out, cosegMeshes(set), r, o, {{"folder", folder.string()}, {"seconds", res->seconds}});
        return std::any(std::shared_ptr<const Result>(std::move(res)));
      },
      [this, request](std::any result) {
        const auto r = std::any_cast<std::shared_ptr<const Result>>(std::move(result));
        m_cosegOut = request.outDir;
        QStringList problems;
        for (const auto& s : r->written.shapes)
          if (s.status != "ok") problems << QString::fromStdString(s.name + ": " + s.status);
        QString how = r->examples > 0 ? tr(", guided by %1 labelled shapes").arg(r->examples) : QString();
        if (request.seed != 1) how += tr(", seed %1").arg(request.seed);
        if (request.runs > 1) how += tr(", voted over %1 seeds").arg(request.runs);
        m_cosegSummary = tr("Co-segmented %1 of %2 shapes into %3 labels (%4 segments%5) in %6 s; written to %7")
                             .arg(r->written.written)
                             .arg(r->written.shapes.size())
                             .arg(r->numLabels)
                             .arg(r->numSegments)
                             .arg(how)
                             .arg(r->seconds, 0, 'f', 1)
                             .arg(QDir::toNativeSeparators(request.outDir));
        if (!problems.isEmpty()) m_cosegSummary += tr(". Not labelled: ") + problems.join(QStringLiteral("; "));
        if (r->scored > 0)
          m_cosegSummary += request.initialOnly
                                ? tr(". Against the label files of %1 shapes: %2% (eq. 4.12, one matching for the set)")
                                      .arg(r->scored)
                                      .arg(100.0 * r->initialAgreement, 0, 'f', 1)
                                : tr(". Against the label files of %1 shapes: initial %2%, refined %3% (eq. 4.12, one "
                                     "matching for the set)")
                                      .arg(r->scored)
                                      .arg(100.0 * r->initialAgreement, 0, 'f', 1)
                                      .arg(100.0 * r->refinedAgreement, 0, 'f', 1);
        for (const std::string& note : r->notes) m_cosegSummary += QStringLiteral(". ") + QString::fromStdString(note);
        m_statusText->setText(m_cosegSummary);
        if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS"))
          QMessageBox::information(this, tr("Co-segment dataset"),
                                   m_cosegSummary + tr(".\n\nEdit > Apply result loads the labels of the open "
                                                       "shape; View > Set overview (Ctrl+G) shows the whole set."));
      });
}

void MainWindow::cosegmentDatasetCommand() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Co-segment dataset"));
  auto* form = new QFormLayout(&dialog);
  const QString folder = shapesFolder();
  auto* folderEdit = new QLineEdit(folder, &dialog);
  auto* outEdit = new QLineEdit(folder.isEmpty() ? QString() : folder + "/coseg", &dialog);
  auto browse = [&dialog](QLineEdit* edit, const QString& title) {
    auto* row = new QWidget(&dialog);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(edit, 1);
    auto* button = new QPushButton(QObject::tr("Browse..."), row);
    QObject::connect(button, &QPushButton::clicked, &dialog, [&dialog, edit, title] {
      const QString d = QFileDialog::getExistingDirectory(&dialog, title, edit->text());
      if (!d.isEmpty()) edit->setText(d);
    });
    layout->addWidget(button);
    return row;
  };
  form->addRow(tr("Shapes folder:"), browse(folderEdit, tr("Folder of meshes of one family")));
  auto* labels = new QSpinBox(&dialog);
  labels->setRange(1, 64);
  labels->setValue(m_doc->hasMesh() && m_doc->labeling().numLabels() >= 2 ? m_doc->labeling().numLabels() : 4);
  labels->setToolTip(tr("L: the maximum number of part classes"));
  auto* labelsRow = new QWidget(&dialog);
  auto* labelsLayout = new QHBoxLayout(labelsRow);
  labelsLayout->setContentsMargins(0, 0, 0, 0);
  labelsLayout->addWidget(labels);
  auto* range = new QCheckBox(tr("try every L up to"), labelsRow);
  range->setToolTip(
      tr("One result per L (each in its own folder L<L>), and a table to choose L by; the "
         "descriptors are computed once"));
  auto* labelsTo = new QSpinBox(labelsRow);
  labelsTo->setRange(1, 64);
  labelsTo->setValue(labels->value() + 2);
  labelsTo->setEnabled(false);
  QObject::connect(range, &QCheckBox::toggled, labelsTo, &QSpinBox::setEnabled);
  labelsLayout->addWidget(range);
  labelsLayout->addWidget(labelsTo);
  labelsLayout->addStretch(1);
  form->addRow(tr("Part classes (L):"), labelsRow);
  form->addRow(tr("Output folder:"), browse(outEdit, tr("Output folder")));
  auto* initialOnly = new QCheckBox(tr("Initial labeling only (no graph-cut refinement)"), &dialog);
  form->addRow(initialOnly);
  auto* guided =
      new QCheckBox(tr("Guided by the labelled shapes of the folder (L and names from their labels)"), &dialog);
  guided->setToolTip(
      tr("Shapes with a label file keep their labels; the others take those labels' names. "
         "With labelled shapes, Tools > Train model usually labels the rest better."));
  QObject::connect(guided, &QCheckBox::toggled, labels, [labels, range, labelsTo](bool on) {
    labels->setEnabled(!on);
    range->setEnabled(!on);
    labelsTo->setEnabled(!on && range->isChecked());
  });
  form->addRow(guided);
  auto* seed = new QSpinBox(&dialog);
  seed->setRange(1, 999999);
  seed->setValue(1);
  seed->setToolTip(
      tr("The directions of the shape-diameter rays. The result depends on them: if a part came out wrong, "
         "another seed is another draw"));
  auto* runs = new QSpinBox(&dialog);
  runs->setRange(1, 9);
  runs->setValue(1);
  runs->setToolTip(
      tr("Co-segment with this many seeds (seed, seed + 1, ...) and give every face the label most runs "
         "agree on: steadier on most sets, at this many times the cost"));
  auto* seedRow = new QWidget(&dialog);
  auto* seedLayout = new QHBoxLayout(seedRow);
  seedLayout->setContentsMargins(0, 0, 0, 0);
  seedLayout->addWidget(seed);
  seedLayout->addWidget(new QLabel(tr("vote over"), seedRow));
  seedLayout->addWidget(runs);
  seedLayout->addWidget(new QLabel(tr("runs"), seedRow));
  seedLayout->addStretch(1);
  form->addRow(tr("Seed:"), seedRow);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  if (folderEdit->text().isEmpty() || outEdit->text().isEmpty()) {
    QMessageBox::warning(this, tr("Co-segment dataset"), tr("Choose a shapes folder and an output folder."));
    return;
  }
  if (range->isChecked() && !guided->isChecked() &&
      (labelsTo->value() <= labels->value() || labelsTo->value() > labels->value() + 15)) {
    QMessageBox::warning(this, tr("Co-segment dataset"),
                         tr("Every L up to %1: choose a last L above %2 and at most %3.")
                             .arg(labelsTo->value())
                             .arg(labels->value())
                             .arg(labels->value() + 15));
    return;
  }
  startCosegmentation({folderEdit->text(), labels->value(), outEdit->text(), initialOnly->isChecked(),
                       guided->isChecked(), range->isChecked() ? labelsTo->value() : 0,
                       static_cast<std::uint64_t>(seed->value()), runs->value()});
}

void MainWindow::setOverviewCommand() {
  const QString folder = shapesFolder();
  if (folder.isEmpty() || !QFileInfo(folder).isDir()) {
    m_statusText->setText(tr("Set overview: open a mesh or a folder of shapes first"));
    return;
  }
  if (m_cosegOut.isEmpty()) {
    showSetOverview(folder);
    return;
  }
  const QString result = QDir::toNativeSeparators(m_cosegOut);
  const QStringList choices{tr("The label files beside the meshes"), tr("The last result (%1)").arg(result),
                            tr("The last result in the colours of the label files beside the meshes, with each "
                               "shape's agreement")};
  int pick = 1;
  if (!qEnvironmentVariableIsSet("PARTSCOPE_NO_DIALOGS")) {
    bool ok = false;
    const QString choice = QInputDialog::getItem(this, tr("Set overview"), tr("Colour the shapes of %1 by").arg(folder),
                                                 choices, 1, false, &ok);
    if (!ok) return;
    pick = static_cast<int>(choices.indexOf(choice));
  }
  showSetOverview(folder, pick == 0 ? QString() : m_cosegOut, pick == 2);
}

void MainWindow::showSetOverview(const QString& folder, const QString& labelsFolder, bool matchTruth) {
  m_statusText->setText(tr("set overview: loading the shapes of %1 ...").arg(folder));
  m_jobs->start(
      QStringLiteral("set overview"),
      [folder, labelsFolder, matchTruth](const RunControl& c) {
        return std::any(std::make_shared<OverviewInput>(loadOverviewInput(folder, labelsFolder, matchTruth, c)));
      },
      [this, folder, labelsFolder, matchTruth](std::any result) {
        auto input = std::any_cast<std::shared_ptr<OverviewInput>>(std::move(result));
        if (input->set.shapes.empty()) {
          m_statusText->setText(tr("Set overview: no meshes in %1").arg(folder));
          return;
        }
        OverviewSheet sheet;
        QApplication::setOverrideCursor(Qt::WaitCursor);
        try {
          sheet = renderOverviewInput(std::move(*input), 160);
        } catch (const std::exception& e) {
          QApplication::restoreOverrideCursor();
          showError(tr("Set overview"), e);
          return;
        }
        QApplication::restoreOverrideCursor();
        auto* dialog = new SetOverviewDialog(std::move(sheet), tr("Set overview: %1").arg(folder), labelsFolder, this);
        connect(dialog, &SetOverviewDialog::openShape, this, [this](const QString& path, const QString& applyFrom) {
          if (!maybeSave()) return;
          m_applyAfterOpen = {path, applyFrom};  // afterOpen applies it to this mesh only
          openPath(path);
        });
        if (!labelsFolder.isEmpty() && !matchTruth) {
          dialog->enableNaming(folder);
          connect(dialog, &SetOverviewDialog::namePartsRequested, this, &MainWindow::nameResultParts);
        }
        m_statusText->setText(tr("Set overview of %1 (%2)").arg(folder, dialog->sheet().labelsSource));
        dialog->show();
        emit overviewShown(dialog);
      });
}

void MainWindow::nameResultParts(const QString& shapesFolder, const QString& resultFolder,
                                 const std::vector<std::pair<std::string, std::string>>& renames,
                                 const QString& outFolder) {
  m_statusText->setText(tr("naming the parts of %1 ...").arg(QDir::toNativeSeparators(resultFolder)));
  m_jobs->start(
      QStringLiteral("name parts"),
      [shapesFolder, resultFolder, renames, outFolder](const RunControl& c) {
        return reportedWork<RenameResultFolderReport>([&] {
          RenameResultFolderReport report = renameResultFolder(shapesFolder.toStdString(), resultFolder.toStdString(),
                                                               renames, outFolder.toStdString(), c);
          if (report.written.empty())
            throw InvalidInput(tr("No result file of %1 fits a mesh of %2.")
                                   .arg(QDir::toNativeSeparators(resultFolder), QDir::toNativeSeparators(shapesFolder))
                                   .toStdString());
          return report;
        });
      },
      [this, shapesFolder, outFolder](std::any result) {
        const auto o = reportedResult<RenameResultFolderReport>(std::move(result));
        if (!o->error.isEmpty()) {
          reportJobError(tr("Name the parts"), o->error);
          return;
        }
        m_cosegOut = outFolder;  // Edit > Apply result and the overview read the named files now
        QString text = tr("Named the labels of %1 result files into %2")
                           .arg(o->report.written.size())
                           .arg(QDir::toNativeSeparators(outFolder)) +
                       skippedText(o->report.skipped);
        for (const std::string& n : o->report.unusedNames)
          text += tr(". No result file has a label '%1'").arg(QString::fromStdString(n));
        m_statusText->setText(text);
        showSetOverview(shapesFolder, outFolder);
      });
}

bool MainWindow::applyCosegResult(const QString& outDir) {
  if (!m_doc->hasMesh() || m_doc->meshPath().isEmpty()) {
    m_statusText->setText(tr("Apply co-segmentation result: open a mesh first"));
    return false;
  }
  QString dir = outDir.isEmpty() ? m_cosegOut : outDir;
  if (dir.isEmpty()) dir = QFileDialog::getExistingDirectory(this, tr("Folder of a co-segmentation result"), m_lastDir);
  if (dir.isEmpty()) return false;
  const std::filesystem::path meshPath(m_doc->meshPath().toStdU16String());
  const std::filesystem::path labelPath =
      std::filesystem::path(dir.toStdU16String()) / (meshPath.stem().string() + ".json");
  try {
    if (!std::filesystem::exists(labelPath))
      throw IoError(labelPath.string(), "no co-segmentation result for this shape in that folder");
    Labeling labels = readLabels(labelPath, *m_doc->mesh());  // InvalidInput: face count differs
    m_doc->replaceLabeling(std::move(labels), tr("Apply co-segmentation result"));
  } catch (const std::exception& e) {
    showError(tr("Apply co-segmentation result"), e);
    return false;
  }
  m_statusText->setText(tr("Applied %1").arg(QString::fromStdString(labelPath.string())));
  return true;
}

}  // namespace partscope::app
