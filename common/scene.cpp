#include "common/scene.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/errors.h"

namespace gw {
namespace {

/// "walls[3].kind" -> "walls[].kind": one registry entry serves every element of an array of tables.
std::string normalize(const std::string& key) {
  std::string out;
  bool in_index = false;
  for (char c : key) {
    if (c == '[') { in_index = true; out += "[]"; continue; }
    if (c == ']') { in_index = false; continue; }
    if (!in_index) out += c;
  }
  return out;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void collect_leaves(const toml::node& node, const std::string& prefix, std::vector<std::string>& out) {
  if (auto* t = node.as_table()) {
    for (auto&& [k, v] : *t) {
      std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      collect_leaves(v, key, out);
    }
  } else if (auto* a = node.as_array(); a && !a->empty() && a->front().is_table()) {
    for (std::size_t i = 0; i < a->size(); ++i) collect_leaves((*a)[i], prefix + "[" + std::to_string(i) + "]", out);
  } else {
    out.push_back(prefix);
  }
}

/// Inserts `value` at dotted `key` (no array indices), creating tables on the way.
void insert_at(toml::table& root, const std::string& key, toml::node&& value, const Scene& scene) {
  toml::table* t = &root;
  std::size_t start = 0, dot;
  while ((dot = key.find('.', start)) != std::string::npos) {
    std::string part = key.substr(start, dot - start);
    auto* sub = t->get(part);
    if (!sub) {
      t->insert(part, toml::table{});
      sub = t->get(part);
    }
    if (!sub->is_table()) scene.fail(key, "cannot override: '" + part + "' is not a table");
    t = sub->as_table();
    start = dot + 1;
  }
  t->insert_or_assign(key.substr(start), std::move(value));
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  std::string l = std::isinf(lo) ? "(-inf" : (lo_open ? "(" : "[") + fmt(lo);
  std::string h = std::isinf(hi) ? "inf)" : fmt(hi) + (hi_open ? ")" : "]");
  return l + ", " + h;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

struct Scene::Impl {
  toml::table root;
  const toml::node* find(const std::string& key) const {
    auto view = root.at_path(key);
    return view.node();
  }
};

Scene::Scene() : impl_(std::make_unique<Impl>()) {}
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;

void Scene::fail(const std::string& key, const std::string& what) const { throw InputError(file_, key, what); }

Scene Scene::from_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return from_string(ss.str(), path, overrides);
}

Scene Scene::from_string(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  Scene s;
  s.file_ = name;
  s.text_ = text;
  s.overrides_ = overrides;
  try {
    s.impl_->root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << "TOML syntax error at line " << e.source().begin.line << ", column " << e.source().begin.column << ": "
        << e.description();
    throw InputError(name, "", msg.str());
  }
  for (const auto& o : overrides) {
    auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(name, o, "override must be key=value");
    std::string key = o.substr(0, eq), value = o.substr(eq + 1);
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      parsed = toml::table{};
      parsed.insert("v", value);  // a bare word is taken as a string
    }
    insert_at(s.impl_->root, key, std::move(*parsed.get("v")), s);
  }
  return s;
}

bool Scene::has(const std::string& key) const { return impl_->find(key) != nullptr; }

void Scene::declare(const std::string& key) { known_.insert(normalize(key)); }

std::optional<double> Scene::find_double(const std::string& key, Range range, const std::string& unit) {
  declare(key);
  const toml::node* n = impl_->find(key);
  if (!n) return std::nullopt;
  double v;
  if (auto d = n->value_exact<double>()) v = *d;
  else if (auto i = n->value_exact<int64_t>()) v = static_cast<double>(*i);
  else fail(key, "expected a number" + (unit.empty() ? "" : " in " + unit));
  if (!range.contains(v))
    fail(key, "value " + fmt(v) + (unit.empty() ? "" : " " + unit) + " outside the allowed range " + range.describe());
  return v;
}

double Scene::get_double(const std::string& key, double fallback, Range range, const std::string& unit) {
  auto v = find_double(key, range, unit);
  return v ? *v : fallback;
}

double Scene::require_double(const std::string& key, Range range, const std::string& unit) {
  auto v = find_double(key, range, unit);
  if (!v) fail(key, "required key is missing (a number in " + unit + ", range " + range.describe() + ")");
  return *v;
}

long long Scene::get_int(const std::string& key, long long fallback, long long lo, long long hi) {
  declare(key);
  const toml::node* n = impl_->find(key);
  if (!n) return fallback;
  auto i = n->value_exact<int64_t>();
  if (!i) fail(key, "expected an integer");
  if (*i < lo || *i > hi)
    fail(key, "value " + std::to_string(*i) + " outside the allowed range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  return *i;
}

long long Scene::require_int(const std::string& key, long long lo, long long hi) {
  if (!has(key)) {
    declare(key);
    fail(key, "required key is missing (an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "])");
  }
  return get_int(key, 0, lo, hi);
}

bool Scene::get_bool(const std::string& key, bool fallback) {
  declare(key);
  const toml::node* n = impl_->find(key);
  if (!n) return fallback;
  auto b = n->value_exact<bool>();
  if (!b) fail(key, "expected true or false");
  return *b;
}

std::string Scene::get_string(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
  declare(key);
  const toml::node* n = impl_->find(key);
  if (!n) return fallback;
  auto s = n->value_exact<std::string>();
  if (!s) fail(key, "expected a string");
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *s) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    fail(key, "unknown value \"" + *s + "\"; allowed: " + list);
  }
  return *s;
}

std::vector<double> Scene::get_double_list(const std::string& key, const std::vector<double>& fallback, Range range,
                                           const std::string& unit) {
  declare(key);
  const toml::node* n = impl_->find(key);
  if (!n) return fallback;
  if (auto* a = n->as_array()) {
    if (a->empty()) fail(key, "empty list");
    std::vector<double> out;
    for (std::size_t i = 0; i < a->size(); ++i) out.push_back(require_double(key + "[" + std::to_string(i) + "]", range, unit));
    return out;
  }
  return {require_double(key, range, unit)};
}

std::size_t Scene::array_size(const std::string& key) {
  declare(key);
  const toml::node* n = impl_->find(key);
  if (!n) return 0;
  auto* a = n->as_array();
  if (!a || (!a->empty() && !a->front().is_table())) fail(key, "expected an array of tables ([[" + key + "]])");
  return a->size();
}

void Scene::check_unknown_keys() const { check_unknown_keys(""); }

void Scene::check_unknown_keys(const std::string& prefix) const {
  // A leaf is in scope when it is `prefix` or starts with `prefix.` / `prefix[` (an array of tables).
  const auto in_scope = [&prefix](const std::string& key) {
    if (prefix.empty() || key == prefix) return true;
    return key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0 &&
           (key[prefix.size()] == '.' || key[prefix.size()] == '[');
  };
  std::vector<std::string> leaves;
  collect_leaves(impl_->root, "", leaves);
  for (const auto& leaf : leaves) {
    std::string norm = normalize(leaf);
    if (!in_scope(norm) || known_.count(norm)) continue;
    // A list-valued key shows up as "key"; an element as "key[]" — both are known if "key" is.
    if (norm.size() > 2 && norm.compare(norm.size() - 2, 2, "[]") == 0 && known_.count(norm.substr(0, norm.size() - 2)))
      continue;
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const auto& k : known_) {
      if (!in_scope(k)) continue;
      std::size_t d = edit_distance(norm, k);
      if (d < best_d) { best_d = d; best = k; }
    }
    std::string hint = best.empty() ? "" : "; did you mean '" + best + "'?";
    throw InputError(file_, leaf, "unknown key" + hint);
  }
}

}  // namespace gw
