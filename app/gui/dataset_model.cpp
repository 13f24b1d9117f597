#include "dataset_model.h"

#include <QFileInfo>

#include "mesh/shape_set.h"

namespace partscope::app {

DatasetModel::DatasetModel(QObject* parent) : QAbstractTableModel(parent) {}

void DatasetModel::setFolder(const QString& folder) {
  beginResetModel();
  m_rows.clear();
  m_folder = folder;
  try {
    for (const auto& p : listMeshFiles(std::filesystem::path(folder.toStdU16String()))) {
      Row r;
      r.meshPath = QString::fromStdU16String(p.u16string());
      r.name = QFileInfo(r.meshPath).completeBaseName();
      if (const auto lp = findLabelFile(p)) r.labelPath = QString::fromStdU16String(lp->u16string());
      r.bytes = QFileInfo(r.meshPath).size();
      m_rows.push_back(std::move(r));
    }
  } catch (...) {
    m_rows.clear();
    m_folder.clear();
    endResetModel();
    throw;
  }
  endResetModel();
}

QString DatasetModel::meshPath(int row) const {
  return row >= 0 && row < static_cast<int>(m_rows.size()) ? m_rows[static_cast<std::size_t>(row)].meshPath : QString();
}

int DatasetModel::rowOfPath(const QString& path) const {
  for (std::size_t i = 0; i < m_rows.size(); ++i)
    if (QFileInfo(m_rows[i].meshPath) == QFileInfo(path)) return static_cast<int>(i);
  return -1;
}

int DatasetModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}
int DatasetModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant DatasetModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid)) return {};
  const Row& r = m_rows[static_cast<std::size_t>(index.row())];
  if (role == MeshPathRole) return r.meshPath;
  if (role == LabelPathRole) return r.labelPath;
  if (role == Qt::ToolTipRole) return r.meshPath;
  if (role == Qt::TextAlignmentRole && index.column() == SizeColumn)
    return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case NameColumn:
      return r.name;
    case LabelsColumn:
      return r.labelPath.isEmpty() ? tr("none") : QFileInfo(r.labelPath).fileName();
    case SizeColumn:
      return QString::number(static_cast<double>(r.bytes) / 1024.0, 'f', 1) + " KB";
    default:
      return {};
  }
}

QVariant DatasetModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case NameColumn:
      return tr("Mesh");
    case LabelsColumn:
      return tr("Labels");
    case SizeColumn:
      return tr("Size");
    default:
      return {};
  }
}

}  // namespace partscope::app
