#pragma once
// The check the folder dialogs (Name the parts, Remove small pieces in every shape) make before they accept
// an output folder, so that the user hears why at once; core checks the same again (requireOutputOutsideInputs).
#include <QString>

namespace partscope::app {

// Why outFolder cannot take the files (empty when it can): none given, or it is the folder of the meshes
// (the files would replace or shadow the shapes' own label files) or labelsFolder (the result read).
// `files` says what is written ("renamed", "cleaned").
QString outputFolderProblem(const QString& shapesFolder, const QString& labelsFolder, const QString& outFolder,
                            const QString& files);

}  // namespace partscope::app
