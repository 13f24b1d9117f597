#pragma once
#include <QString>

namespace partscope::app {
// GUI benchmark (prints figures, not pass/fail): brush update (pick + relabel + redraw) and fill
// at ~brushFaces faces, open-to-first-frame and orbit frame time at `largeFaces` faces, obtained by
// midpoint subdivision of the given real mesh. Returns the process exit status.
int runGuiBench(const QString& meshPath, int largeFaces, int brushFaces = 100000);
}  // namespace partscope::app
