#include "set_overview.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetrics>
#include <QFormLayout>
#include <QDialogButtonBox>
#include <QLineEdit>
#include <QDir>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "eval/result_folder.h"
#include "mesh_view.h"
#include "output_folder.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace partscope::app {

namespace {
QColor toQColor(const Rgb& c) { return QColor(c[0], c[1], c[2]); }

// A tile with only a note on it (the mesh could not be read).
QImage noteTile(int size, const QString& note) {
  QImage img(size, size, QImage::Format_RGB32);
  img.fill(QColor(235, 235, 235));
  QPainter p(&img);
  p.setPen(QColor(150, 30, 30));
  // The largest font (down to 5 points) at which the note fits the tile.
  const QRect box = img.rect().adjusted(4, 4, -4, -4);
  QFont font = p.font();
  for (double pt = font.pointSizeF() > 0 ? font.pointSizeF() : 9.0; pt >= 5.0; pt -= 0.5) {
    font.setPointSizeF(pt);
    if (QFontMetrics(font).boundingRect(box, Qt::AlignCenter | Qt::TextWordWrap, note).height() <= box.height()) break;
  }
  p.setFont(font);
  p.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, note);
  return img;
}
}  // namespace

OverviewInput loadOverviewInput(const QString& folder, const QString& labelsFolder, bool matchTruth,
                                const RunControl& control) {
  namespace fs = std::filesystem;
  const fs::path dir(folder.toStdU16String()), labels(labelsFolder.toStdU16String());
  ShapeSetOptions o;
  o.badLabelsSkipShape = false;  // an unreadable label file leaves its shape unlabelled, with the reason
  OverviewInput in;
  if (labelsFolder.isEmpty() || !matchTruth) {
    o.labelsFolder = labels;
    in.set = loadShapeSet(dir, o, control);
    in.source = labelsFolder.isEmpty() ? QObject::tr("label files beside the meshes")
                                       : QObject::tr("labels from %1").arg(labelsFolder);
    return in;
  }
  if (sameFile(dir, labels))
    throw InvalidInput(labelsFolder.toStdString() +
                       ": the result folder is the shapes folder, whose label files are the truth itself");
  in.set = loadShapeSet(dir, o, control);
  if (in.set.vocabulary.empty())
    throw InvalidInput(folder.toStdString() + ": no label files beside the meshes to match the result to");
  const ResultFolderScores scores = scoreResultFolder(in.set, labels, ResultMatching::Set);
  ResultsInTruthLabels shown = resultsInTruthLabels(in.set, scores);
  in.set.vocabulary = shown.names;
  in.set.vocabularyColours = shown.colours;
  for (std::size_t k = 0; k < in.set.shapes.size(); ++k) {
    ShapeEntry& e = in.set.shapes[k];
    const ResultShapeScore& r = scores.shapes[k];
    e.labels = std::move(shown.labels[k]);
    if (!r.evaluated && e.loaded && e.labelError.empty()) e.labelError = r.problem;  // keep why the truth is unusable
    in.scores.push_back(r.evaluated ? r.accuracy : -1.0);
    in.notes.push_back(r.evaluated ? QString::fromStdString(r.problem) : QString());
  }
  in.source =
      QObject::tr("the result in %1, in the colours of the label files beside the meshes; agreement %2%, mean IoU %3%")
          .arg(labelsFolder)
          .arg(100.0 * scores.mean, 0, 'f', 1)
          .arg(100.0 * scores.meanIou, 0, 'f', 1);
  return in;
}

OverviewSheet renderOverviewInput(OverviewInput input, int tileSize) {
  const std::vector<double> scores = std::move(input.scores);
  const std::vector<QString> notes = std::move(input.notes);
  OverviewSheet sheet = renderOverview(std::move(input.set), tileSize);
  for (std::size_t k = 0; k < sheet.tiles.size(); ++k) {
    if (k < scores.size() && scores[k] >= 0.0) {
      sheet.tiles[k].score = scores[k];
      sheet.tiles[k].detail = QString("%1%").arg(100.0 * scores[k], 0, 'f', 1);
    }
    if (k < notes.size() && !notes[k].isEmpty()) sheet.tiles[k].note = notes[k];
  }
  sheet.labelsSource = input.source;
  return sheet;
}

OverviewSheet renderOverview(ShapeSet set, int tileSize, const std::function<bool(int, int)>& progress) {
  if (tileSize < 32 || tileSize > 2048) throw InvalidInput("set overview: the tile size must be 32 to 2048 pixels");
  OverviewSheet sheet;
  sheet.vocabulary = set.vocabulary;
  sheet.colours = set.vocabularyColours;
  // One view, reused: realised off screen at the tile size, so grabbing it renders one frame each.
  widgets::MeshView view;
  view.setAttribute(Qt::WA_DontShowOnScreen);
  view.resize(tileSize, tileSize);
  view.show();
  const int n = static_cast<int>(set.shapes.size());
  for (int i = 0; i < n; ++i) {
    if (progress && !progress(i, n)) break;
    ShapeEntry& e = set.shapes[static_cast<std::size_t>(i)];
    OverviewTile t;
    t.name = QString::fromStdString(e.name);
    t.meshPath = QString::fromStdU16String(e.meshPath.u16string());
    if (!e.loaded || !e.mesh.hasSurface()) {  // as info: nothing to draw
      t.note = !e.loaded                ? QString::fromStdString(e.error)
               : e.mesh.numFaces() == 0 ? QObject::tr("the mesh has no faces")
                                        : QObject::tr("the mesh has zero area");
      t.image = noteTile(tileSize, t.note);
      sheet.tiles.push_back(std::move(t));
      continue;
    }
    auto mesh = std::make_shared<const Mesh>(std::move(e.mesh));
    view.setMesh(mesh);
    if (e.labels) {
      view.setLabels(e.labels->faceLabels, sheet.colours);
      view.setColourMode(widgets::MeshView::ColourMode::Labels);
      t.labelled = true;
    } else {
      view.setColourMode(widgets::MeshView::ColourMode::Shading);
      t.note = e.labelError.empty() ? QObject::tr("no labels") : QString::fromStdString(e.labelError);
    }
    view.resetView();
    QImage shot = view.screenshot();
    if (shot.isNull()) {
      t.note = QObject::tr("could not be rendered");
      shot = noteTile(tileSize, t.note);
    }
    // Device pixels (HiDPI) back to the tile size.
    t.image = shot.size() == QSize(tileSize, tileSize)
                  ? shot.convertToFormat(QImage::Format_RGB32)
                  : shot.scaled(tileSize, tileSize, Qt::IgnoreAspectRatio, Qt::SmoothTransformation)
                        .convertToFormat(QImage::Format_RGB32);
    sheet.tiles.push_back(std::move(t));
  }
  view.hide();
  // In a set without any labels, "no labels" under every shape says nothing.
  if (std::none_of(sheet.tiles.begin(), sheet.tiles.end(), [](const OverviewTile& t) { return t.labelled; }))
    for (OverviewTile& t : sheet.tiles)
      if (t.note == QObject::tr("no labels")) t.note.clear();
  return sheet;
}

QImage composeContactSheet(const OverviewSheet& sheet, int columns) {
  const int count = static_cast<int>(sheet.tiles.size());
  columns = std::max(1, std::min(columns, std::max(1, count)));
  const int rows = (count + columns - 1) / columns;
  const int tile = count > 0 ? sheet.tiles.front().image.width() : 128;
  const QFont font = QApplication::font();
  const QFontMetrics fm(font);
  const int gap = 8, captionHeight = 2 * fm.height() + 4;
  const int cellW = tile + gap, cellH = tile + captionHeight + gap;
  // Legend: one swatch and name a label, wrapped to the sheet's width.
  const int width = std::max(columns * cellW + gap, 320);
  std::vector<QRect> swatches;
  int x = gap, y = 0, legendRows = sheet.vocabulary.empty() ? 0 : 1;
  for (const std::string& name : sheet.vocabulary) {
    const int w = fm.height() + 6 + fm.horizontalAdvance(QString::fromStdString(name)) + 16;
    if (x + w > width - gap && x > gap) {
      x = gap;
      y += fm.height() + 6;
      ++legendRows;
    }
    swatches.emplace_back(x, y, w, fm.height());
    x += w;
  }
  const int legendTop = gap + rows * cellH;
  const int height = legendTop + legendRows * (fm.height() + 6) + gap;
  QImage img(width, height, QImage::Format_RGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setFont(font);
  for (int i = 0; i < count; ++i) {
    const OverviewTile& t = sheet.tiles[static_cast<std::size_t>(i)];
    const int cx = gap + (i % columns) * cellW, cy = gap + (i / columns) * cellH;
    p.drawImage(QRect(cx, cy, tile, tile), t.image);
    p.setPen(Qt::black);
    const QRect caption(cx, cy + tile + 2, tile, fm.height());
    p.drawText(caption, Qt::AlignHCenter | Qt::AlignTop, fm.elidedText(t.name, Qt::ElideMiddle, tile));
    if (!t.note.isEmpty() || !t.detail.isEmpty()) {
      p.setPen(t.note.isEmpty() ? QColor(Qt::black) : QColor(150, 30, 30));
      p.drawText(caption.translated(0, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                 fm.elidedText(t.note.isEmpty() ? t.detail : t.note, Qt::ElideRight, tile));
    }
  }
  p.setPen(Qt::black);
  for (std::size_t k = 0; k < swatches.size(); ++k) {
    const QRect r = swatches[k].translated(0, legendTop);
    const Rgb c = k < sheet.colours.size() ? sheet.colours[k] : defaultLabelColour(static_cast<int>(k));
    p.fillRect(QRect(r.x(), r.y(), fm.height(), fm.height()), toQColor(c));
    p.drawText(QRect(r.x() + fm.height() + 6, r.y(), r.width(), r.height()), Qt::AlignLeft | Qt::AlignVCenter,
               QString::fromStdString(sheet.vocabulary[k]));
  }
  return img;
}

bool savePngAtomically(const QImage& img, const QString& path) {
  if (img.isNull()) return false;
  QSaveFile f(path);  // a temporary beside path, renamed on commit
  if (!f.open(QIODevice::WriteOnly)) return false;
  if (!img.save(&f, "PNG")) {
    f.cancelWriting();
    return false;
  }
  return f.commit();
}

SetOverviewDialog::SetOverviewDialog(OverviewSheet sheet, const QString& title, const QString& resultFolder,
                                     QWidget* parent)
    : QDialog(parent), m_sheet(std::move(sheet)), m_resultFolder(resultFolder) {
  setWindowTitle(title);
  setAttribute(Qt::WA_DeleteOnClose);
  auto* layout = new QVBoxLayout(this);
  int labelled = 0;
  for (const OverviewTile& t : m_sheet.tiles) labelled += t.labelled ? 1 : 0;
  auto* summary = new QLabel(tr("%1 shapes, %2 with labels (%3). Double-click a shape to open it.")
                                 .arg(m_sheet.tiles.size())
                                 .arg(labelled)
                                 .arg(m_sheet.labelsSource),
                             this);
  summary->setWordWrap(true);
  layout->addWidget(summary);
  m_list = new QListWidget(this);
  m_list->setViewMode(QListView::IconMode);
  m_list->setResizeMode(QListView::Adjust);
  m_list->setMovement(QListView::Static);
  m_list->setUniformItemSizes(true);
  const int tile = m_sheet.tiles.empty() ? 128 : m_sheet.tiles.front().image.width();
  m_list->setIconSize(QSize(tile, tile));
  bool scored = false;
  for (std::size_t k = 0; k < m_sheet.tiles.size(); ++k) {
    const OverviewTile& t = m_sheet.tiles[k];
    auto* item = new QListWidgetItem(QIcon(QPixmap::fromImage(t.image)),
                                     t.detail.isEmpty() ? t.name : t.name + QStringLiteral("  ") + t.detail, m_list);
    item->setData(Qt::UserRole, t.meshPath);
    item->setData(Qt::UserRole + 1, static_cast<int>(k));
    item->setToolTip(t.note.isEmpty() ? t.meshPath : t.meshPath + "\n" + t.note);
    scored = scored || t.score >= 0.0;
  }
  layout->addWidget(m_list, 1);
  connect(m_list, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    const bool apply = m_applyResult && m_applyResult->isChecked();
    emit openShape(item->data(Qt::UserRole).toString(), apply ? m_resultFolder : QString());
  });
  // Legend: the label colours.
  if (!m_sheet.vocabulary.empty()) {
    QString html;
    for (std::size_t k = 0; k < m_sheet.vocabulary.size(); ++k) {
      const Rgb c = k < m_sheet.colours.size() ? m_sheet.colours[k] : defaultLabelColour(static_cast<int>(k));
      html += QString("<span style='background-color:%1'>&nbsp;&nbsp;&nbsp;&nbsp;</span>&nbsp;%2&nbsp;&nbsp; ")
                  .arg(QString::fromStdString(colourToHex(c)),
                       QString::fromStdString(m_sheet.vocabulary[k]).toHtmlEscaped());
    }
    auto* legend = new QLabel(html, this);
    legend->setWordWrap(true);
    layout->addWidget(legend);
  }
  auto* row = new QHBoxLayout;
  m_buttons = row;
  if (!m_resultFolder.isEmpty()) {
    m_applyResult = new QCheckBox(tr("Open with the result applied"), this);
    m_applyResult->setChecked(true);
    m_applyResult->setToolTip(
        tr("After opening a shape, load its result as one undoable step (Edit > Apply result), "
           "to fix it by hand. Save still writes the shape's own label file."));
    row->addWidget(m_applyResult);
  }
  if (scored) {
    m_order = new QComboBox(this);
    m_order->addItems({tr("In folder order"), tr("Lowest agreement first")});
    row->addWidget(m_order);
    connect(m_order, &QComboBox::currentIndexChanged, this, [this](int i) { setWorstFirst(i == 1); });
  }
  row->addWidget(new QLabel(tr("Columns:"), this));
  m_columns = new QSpinBox(this);
  m_columns->setRange(1, 50);
  m_columns->setValue(std::clamp(static_cast<int>(std::ceil(std::sqrt(m_sheet.tiles.size()))), 1, 10));
  row->addWidget(m_columns);
  auto* save = new QPushButton(tr("Save contact sheet..."), this);
  row->addWidget(save);
  row->addStretch(1);
  auto* close = new QPushButton(tr("Close"), this);
  row->addWidget(close);
  layout->addLayout(row);
  connect(close, &QPushButton::clicked, this, &QDialog::close);
  connect(save, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save contact sheet"), QString(), tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    if (!saveContactSheet(path, m_columns->value()))
      QMessageBox::warning(this, tr("Save contact sheet"), tr("Cannot write %1").arg(path));
  });
  resize(std::min(1200, 6 * (tile + 24) + 40), std::min(900, 3 * (tile + 40) + 160));
}

void SetOverviewDialog::setWorstFirst(bool on) {
  std::vector<QListWidgetItem*> items;
  while (m_list->count() > 0) items.push_back(m_list->takeItem(0));
  const auto index = [](const QListWidgetItem* it) { return it->data(Qt::UserRole + 1).toInt(); };
  std::stable_sort(items.begin(), items.end(), [&](const QListWidgetItem* a, const QListWidgetItem* b) {
    if (!on) return index(a) < index(b);
    const double sa = m_sheet.tiles[static_cast<std::size_t>(index(a))].score;
    const double sb = m_sheet.tiles[static_cast<std::size_t>(index(b))].score;
    if ((sa >= 0.0) != (sb >= 0.0)) return sa >= 0.0;  // shapes without a score last
    return sa < sb;
  });
  for (QListWidgetItem* it : items) m_list->addItem(it);
  if (m_order && m_order->currentIndex() != (on ? 1 : 0)) m_order->setCurrentIndex(on ? 1 : 0);
}

void SetOverviewDialog::enableNaming(const QString& shapesFolder) {
  if (m_resultFolder.isEmpty() || m_nameButton) return;
  m_shapesFolder = shapesFolder;
  m_nameButton = new QPushButton(tr("Name the parts..."), this);
  m_nameButton->setToolTip(
      tr("Give the result's labels names (part0 = seat, ...) in every shape's label file at "
         "once, written to a new folder; labels given one name merge."));
  m_buttons->insertWidget(m_applyResult ? 1 : 0, m_nameButton);
  connect(m_nameButton, &QPushButton::clicked, this, [this] {
    PartNamingDialog d(m_sheet.vocabulary, m_sheet.colours, m_resultFolder, this);
    if (d.exec() != QDialog::Accepted) return;
    const QString why = requestNaming(d.renames(), d.outputFolder());
    if (!why.isEmpty()) QMessageBox::warning(this, tr("Name the parts"), why);
  });
}

QString SetOverviewDialog::requestNaming(const std::vector<std::pair<std::string, std::string>>& renames,
                                         const QString& outFolder) {
  if (renames.empty()) return tr("No label has a new name.");
  const QString problem = outputFolderProblem(m_shapesFolder, m_resultFolder, outFolder, tr("renamed"));
  if (!problem.isEmpty()) return problem;
  emit namePartsRequested(m_shapesFolder, m_resultFolder, renames, outFolder);
  return {};
}

PartNamingDialog::PartNamingDialog(const std::vector<std::string>& names, const std::vector<Rgb>& colours,
                                   const QString& resultFolder, QWidget* parent)
    : QDialog(parent), m_names(names) {
  setWindowTitle(tr("Name the parts"));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(tr("A name for each label of %1 (empty = keep it). Labels given one name merge.")
                               .arg(QDir::toNativeSeparators(resultFolder)),
                           this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  auto* form = new QFormLayout;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const Rgb c = k < colours.size() ? colours[k] : defaultLabelColour(static_cast<int>(k));
    auto* swatch =
        new QLabel(QString("<span style='background-color:%1'>&nbsp;&nbsp;&nbsp;&nbsp;</span>&nbsp;%2")
                       .arg(QString::fromStdString(colourToHex(c)), QString::fromStdString(names[k]).toHtmlEscaped()),
                   this);
    auto* edit = new QLineEdit(this);
    edit->setPlaceholderText(QString::fromStdString(names[k]));
    form->addRow(swatch, edit);
    m_edits.push_back(edit);
  }
  layout->addLayout(form);
  auto* outRow = new QHBoxLayout;
  outRow->addWidget(new QLabel(tr("Output folder:"), this));
  const QString base = QDir::cleanPath(resultFolder);
  m_output = new QLineEdit(base.isEmpty() ? QString() : base + QStringLiteral("_named"), this);
  m_output->setMinimumWidth(360);
  outRow->addWidget(m_output, 1);
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Output folder"), m_output->text());
    if (!dir.isEmpty()) m_output->setText(dir);
  });
  outRow->addWidget(browse);
  layout->addLayout(outRow);
  auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(box, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(box);
}

std::vector<std::pair<std::string, std::string>> PartNamingDialog::renames() const {
  std::vector<std::pair<std::string, std::string>> r;
  for (std::size_t k = 0; k < m_names.size(); ++k) {
    const std::string name = m_edits[k]->text().trimmed().toStdString();
    if (!name.empty() && name != m_names[k]) r.emplace_back(m_names[k], name);
  }
  return r;
}

QString PartNamingDialog::outputFolder() const { return m_output->text().trimmed(); }

bool SetOverviewDialog::saveContactSheet(const QString& path, int columns) const {
  return savePngAtomically(composeContactSheet(m_sheet, columns), path);
}

int runContactSheet(const QString& folder, const QString& labelsFolder, bool matchTruth, const QString& out,
                    int columns, int tile) {
  auto fail = [](const QString& message) {
    std::fprintf(stderr, "partscope: %s\n", qPrintable(message));
    return 1;
  };
  if (!out.endsWith(".png", Qt::CaseInsensitive))
    return fail("--contact-sheet writes a PNG: the file name must end in .png, not '" + out + "'");
  if (columns < 1) return fail("--columns must be >= 1");
  if (tile < 32 || tile > 2048) return fail("--tile must be 32 to 2048 pixels");
  if (!labelsFolder.isEmpty() && !QFileInfo(labelsFolder).isDir())
    return fail("--labels-from: " + labelsFolder + " is not a folder");
  if (matchTruth && labelsFolder.isEmpty()) return fail("--match-truth goes with --labels-from");
  try {
    OverviewInput input = loadOverviewInput(folder, labelsFolder, matchTruth);
    if (input.set.shapes.empty()) return fail(folder + ": no meshes (.off .obj .ply .stl .gltf .glb) in this folder");
    const QString source = input.source;
    OverviewSheet sheet = renderOverviewInput(std::move(input), tile);
    if (!savePngAtomically(composeContactSheet(sheet, columns), out)) return fail("cannot write " + out);
    int labelled = 0;
    for (const OverviewTile& t : sheet.tiles) {
      labelled += t.labelled ? 1 : 0;
      if (!t.note.isEmpty() || !t.detail.isEmpty())
        std::printf("  %s: %s\n", qPrintable(t.name), qPrintable(t.note.isEmpty() ? t.detail : t.note));
    }
    std::printf("wrote %s (%zu shapes, %d with labels; %s)\n", qPrintable(out), sheet.tiles.size(), labelled,
                qPrintable(source));
    return 0;
  } catch (const std::exception& e) {
    return fail(QString::fromUtf8(e.what()));
  }
}

}  // namespace partscope::app
