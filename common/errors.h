#pragma once
/// \file errors.h
/// The thrown error types that the apps turn into a one-line message and an exit code.
/// Debug preconditions use assert(); these are for input, I/O and numerical failures.
#include <stdexcept>
#include <string>

namespace gw {

/// Bad user input (scene file, command line, input file): exit code 2.
class InputError : public std::runtime_error {
public:
  /// \param file the offending file (may be empty), \param key the offending key (may be empty).
  InputError(const std::string& file, const std::string& key, const std::string& what)
      : std::runtime_error(compose(file, key, what)), file_(file), key_(key) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

private:
  static std::string compose(const std::string& file, const std::string& key, const std::string& what) {
    std::string s;
    if (!file.empty()) s += file + ": ";
    if (!key.empty()) s += "key '" + key + "': ";
    return one_line(s + what);
  }
  /// The message on one line: control characters (the newlines of a multi-line TOML string, a tab)
  /// as C escapes ("\n", "\t", "\x1b").
  static std::string one_line(const std::string& text) {
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (const char c : text) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '\n') out += "\\n";
      else if (c == '\r') out += "\\r";
      else if (c == '\t') out += "\\t";
      else if (u < 0x20 || u == 0x7f) out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
      else out += c;
    }
    return out;
  }
  std::string file_, key_;
};

/// Failure to read or write a file: exit code 3.
class IoError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A simulation that became unstable (non-finite values, energy blow-up): exit code 4.
class NumericalError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Exit codes used by every app.
enum ExitCode : int { kExitOk = 0, kExitInput = 2, kExitIo = 3, kExitNumerical = 4, kExitOther = 1 };

}  // namespace gw
