#pragma once
// DatasetModel: the meshes of a folder (core listMeshFiles) as a table for the dataset browser:
// name, label file (found by name with core findLabelFile), file size. Nothing is loaded; opening
// a row is the window's job. Role Qt::UserRole gives the mesh path, UserRole + 1 the label path.
#include <QAbstractTableModel>
#include <QString>
#include <vector>

namespace partscope::app {

class DatasetModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { NameColumn, LabelsColumn, SizeColumn, ColumnCount };
  static constexpr int MeshPathRole = Qt::UserRole;
  static constexpr int LabelPathRole = Qt::UserRole + 1;

  explicit DatasetModel(QObject* parent = nullptr);

  // Lists folder. Throws IoError when it is not a readable folder (the model is emptied).
  void setFolder(const QString& folder);
  QString folder() const { return m_folder; }
  QString meshPath(int row) const;
  int rowOfPath(const QString& meshPath) const;  // -1 when absent

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  struct Row {
    QString name, meshPath, labelPath;
    qint64 bytes = 0;
  };
  QString m_folder;
  std::vector<Row> m_rows;
};

}  // namespace partscope::app
