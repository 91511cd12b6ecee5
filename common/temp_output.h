#pragma once
/// \file temp_output.h
/// Atomic outputs: a tool writes into a temporary file next to its output and renames it into place
/// only when everything was written. The temporary name is unique per process (mkstemp: OUT.tmp.XXXXXX
/// in the output's directory, so concurrent runs onto one output never share it), and it is removed
/// when the tool fails, when the object goes out of scope uncommitted, and when the process is stopped
/// by SIGINT, SIGTERM or SIGHUP.
#include <string>

namespace gw {

/// One temporary file for `final_path` (see the file comment). Not copyable: it owns the file.
class TempOutput {
public:
  /// Creates the empty temporary file (mode 0666 less the umask, like an ordinary new file) and
  /// registers it for removal on a stopping signal; throws gw::IoError naming the output when the
  /// directory cannot take it.
  explicit TempOutput(const std::string& final_path);
  /// Removes the temporary file unless commit() succeeded.
  ~TempOutput();
  TempOutput(const TempOutput&) = delete;
  TempOutput& operator=(const TempOutput&) = delete;

  /// The temporary file's name, to be written.
  const std::string& path() const { return tmp_; }
  /// The output's name.
  const std::string& final_path() const { return final_; }
  /// Renames the temporary file onto the output (atomic within one file system); gw::IoError on failure.
  void commit();

private:
  std::string final_, tmp_;
  int slot_ = -1;  // index in the signal-time removal table, -1 when not registered
  bool committed_ = false;
};

/// Installs (again, if something replaced them) the handlers that remove every registered temporary
/// file when SIGINT, SIGTERM or SIGHUP arrives and then end the process by that signal (a signal the
/// caller ignores stays ignored), and ignores SIGXFSZ so that exceeding a file-size limit is a failed write (reported as an
/// I/O error) rather than a kill. Every TempOutput calls it; tools may call it earlier.
void install_output_cleanup();

/// Turns the first SIGINT or SIGTERM into a request to stop (read with stop_signal()) instead of the
/// removal and the end of the process: a tool with a time loop stops at its next step, writes what it
/// has and exits. A second such signal, and SIGHUP, still remove the temporary files and end the process.
void request_stop_on_signal();
/// The signal whose arrival requested a stop (request_stop_on_signal()), 0 while none has.
int stop_signal();

}  // namespace gw
