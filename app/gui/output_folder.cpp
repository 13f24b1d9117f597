#include "output_folder.h"

#include <QDir>
#include <QObject>
#include <filesystem>

#include "util/atomic_file.h"

namespace partscope::app {

QString outputFolderProblem(const QString& shapesFolder, const QString& labelsFolder, const QString& outFolder,
                            const QString& files) {
  if (outFolder.trimmed().isEmpty()) return QObject::tr("Choose an output folder for the %1 label files.").arg(files);
  const std::filesystem::path out(outFolder.trimmed().toStdU16String());
  if (!labelsFolder.isEmpty() && sameFile(out, std::filesystem::path(labelsFolder.toStdU16String())))
    return QObject::tr("The output folder is the result folder %1: choose another one (the results stay as they are).")
        .arg(QDir::toNativeSeparators(labelsFolder));
  if (sameFile(out, std::filesystem::path(shapesFolder.toStdU16String())))
    return QObject::tr(
               "The output folder is the folder of the meshes %1: the %2 files would replace or shadow the shapes' "
               "own label files. Choose another one.")
        .arg(QDir::toNativeSeparators(shapesFolder), files);
  return {};
}

}  // namespace partscope::app
