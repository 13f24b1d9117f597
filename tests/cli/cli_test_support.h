#pragma once
// Shared by the CLI tests: runs build/bin/partscope-cli as a subprocess and captures its exit
// code, stdout and stderr, so every test checks the documented exit status (app/cli/cli.h:
// 0 success, 1 bad input or usage, 2 internal error) the same way.
#include <QByteArray>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace partscope::test {

struct CliRun {
  int code = -1;  // exit code; -1 when the program crashed, timed out or could not be started
  QByteArray out, err;
};

inline QString cliProgram() { return QString(PARTSCOPE_BIN_DIR) + "/partscope-cli"; }

// Runs partscope-cli with args and waits up to timeoutMs. A crash, a timeout or a program that
// does not start gives code -1 and says so in err (a timed-out QProcess would otherwise report
// exit code 0 and a hung command would pass as a success). Threading: any thread.
inline CliRun runCli(const QStringList& args, int timeoutMs = 300000) {
  QProcess p;
  p.start(cliProgram(), args);
  if (!p.waitForStarted(30000)) return {-1, {}, ("could not start " + cliProgram() + ": " + p.errorString()).toUtf8()};
  if (!p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished(10000);
    return {
        -1, p.readAllStandardOutput(),
        p.readAllStandardError() + "\n[test] partscope-cli timed out after " + QByteArray::number(timeoutMs) + " ms"};
  }
  CliRun r{p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
           p.readAllStandardError()};
  if (p.exitStatus() != QProcess::NormalExit) r.err += "\n[test] partscope-cli crashed";
  return r;
}

// The whole content of a file (empty when it cannot be read).
inline QByteArray readWholeFile(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Writes bytes to a file, replacing it; false when the file cannot be written.
inline bool writeWholeFile(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

}  // namespace partscope::test
