#pragma once
/// \file scene.h
/// The scene reader: a TOML document (toml++) with typed, range-checked access by dotted key,
/// `--set key=value` overrides, and a final check that reports every key nobody asked for together
/// with the closest valid name. Every failure is a gw::InputError naming the file and the key.
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace gw {

/// An allowed interval for a numeric key; `lo_open`/`hi_open` exclude the end point.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  /// (0, inf): strictly positive.
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  /// [0, inf).
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  bool contains(double v) const;
  std::string describe() const;
};

/// A parsed scene file. Keys are dotted paths ("material.k_n", "walls[1].kind").
class Scene {
public:
  /// Parses `path`, then applies `overrides` ("key=value", value in TOML syntax; bare words are strings).
  static Scene from_file(const std::string& path, const std::vector<std::string>& overrides = {});
  /// Parses TOML text; `name` stands in for the file name in messages.
  static Scene from_string(const std::string& text, const std::string& name = "<scene>",
                           const std::vector<std::string>& overrides = {});
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  ~Scene();

  const std::string& file() const { return file_; }
  /// The scene text exactly as read (before overrides), for provenance.
  const std::string& text() const { return text_; }
  /// The overrides as given, for provenance.
  const std::vector<std::string>& overrides() const { return overrides_; }

  bool has(const std::string& key) const;
  double get_double(const std::string& key, double fallback, Range range, const std::string& unit);
  double require_double(const std::string& key, Range range, const std::string& unit);
  std::optional<double> find_double(const std::string& key, Range range, const std::string& unit);
  long long get_int(const std::string& key, long long fallback, long long lo, long long hi);
  long long require_int(const std::string& key, long long lo, long long hi);
  bool get_bool(const std::string& key, bool fallback);
  std::string get_string(const std::string& key, const std::string& fallback,
                         const std::vector<std::string>& allowed = {});
  /// A numeric key that may be a single number or a list of numbers (used for sweeps).
  std::vector<double> get_double_list(const std::string& key, const std::vector<double>& fallback, Range range,
                                      const std::string& unit);
  /// Number of entries of an array of tables ("walls" for [[walls]]); 0 when absent.
  std::size_t array_size(const std::string& key);
  /// Marks a key as known without reading it (e.g. a table handled elsewhere).
  void declare(const std::string& key);

  /// Throws InputError for the first key in the document that was never asked for,
  /// suggesting the closest known key.
  void check_unknown_keys() const;
  /// The same check restricted to the keys under `prefix.` (and `prefix` itself): for a tool that reads
  /// only its own table of a scene shared with other tools. Suggestions come from the known keys
  /// under the same prefix.
  void check_unknown_keys(const std::string& prefix) const;

  /// Raises an InputError about `key` in this scene's file.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

private:
  Scene();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string file_, text_;
  std::vector<std::string> overrides_;
  std::set<std::string> known_;  // normalized keys ("walls[].kind") that the program asked for
};

/// Edit distance between two strings (for "did you mean" suggestions).
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace gw
