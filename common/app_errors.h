#pragma once
/// \file app_errors.h
/// The one place where the apps turn the project's thrown errors into a one-line message on stderr and
/// the exit code of errors.h (2 input, 3 I/O, 4 numerical, 1 anything else).
#include <cstdio>
#include <exception>
#include <fstream>
#include <functional>
#include <string>

#include "common/errors.h"
#include "common/temp_output.h"

namespace gw {

/// Runs `body` (returning the exit code) and reports any error as "<tool>: <kind>: <message>";
/// `on_error` runs before the message (e.g. to remove a half-written temporary file).
template <class Body>
int run_reporting_errors(const char* tool, Body&& body, const std::function<void()>& on_error = {}) {
  auto fail = [&](const char* kind, const std::exception& e, int code) {
    if (on_error) on_error();
    std::fprintf(stderr, "%s: %s: %s\n", tool, kind, e.what());
    return code;
  };
  try {
    return body();
  } catch (const InputError& e) {
    return fail("error", e, kExitInput);
  } catch (const IoError& e) {
    return fail("I/O error", e, kExitIo);
  } catch (const NumericalError& e) {
    return fail("numerical error", e, kExitNumerical);
  } catch (const std::exception& e) {
    return fail("error", e, kExitOther);
  }
}

/// Writes `text` and a newline into the temporary file of `tmp` (to be committed by the caller); a failed
/// open or write is a gw::IoError naming `what` and the output.
inline void write_text(const TempOutput& tmp, const std::string& text, const std::string& what) {
  std::ofstream out(tmp.path());
  out << text << "\n";
  out.close();
  if (!out) throw IoError("cannot write " + what + " " + tmp.final_path());
}

/// Writes a tool's JSON summary (`text`) to `path` atomically (common/temp_output.h); a failed open or
/// write is a gw::IoError naming the file.
inline void write_summary_file(const std::string& path, const std::string& text) {
  TempOutput tmp(path);
  write_text(tmp, text, "summary");
  tmp.commit();
}

}  // namespace gw
