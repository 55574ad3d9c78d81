#pragma once
// The strict YAML reader behind scenario files (and the matrix files of reports/): reads a mapping
// into a struct through its visit() (fields.hpp), rejects unknown and duplicate keys before reading,
// and raises ScenarioError at the offending node's file:line:column with the dotted key.
// Internal (detail/): the scenario and matrix parsers use it; users read files through
// parse_scenario_file and matrix::parse_matrix_file, and quadfault.hpp does not include it.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/detail/typed_variant.hpp"
#include "quadfault/faults/scenario_error.hpp"

namespace quadfault::faults::yaml {

/// 1-based position of a mark; none for yaml-cpp's null mark.
[[nodiscard]] std::optional<SourcePosition> position_of(const YAML::Mark& mark);
/// A node as the error messages show it: the scalar, or the flow form of a collection.
[[nodiscard]] std::string value_text(const YAML::Node& node);
/// "a sequence", "a mapping", "a scalar" or "nothing".
[[nodiscard]] std::string kind_of(const YAML::Node& node);
/// names joined with ", ".
[[nodiscard]] std::string joined(const std::vector<std::string>& names);
/// Whether text is well-formed UTF-8 (every name and text ends up in JSON and Markdown outputs).
[[nodiscard]] bool is_utf8(std::string_view text) noexcept;

/// The file being parsed: raises errors at a node's position and remembers where each dotted key
/// was, so that errors found after parsing (validate()) point into the file too.
class Context {
 public:
  explicit Context(std::string file) : file_(std::move(file)) {}
  [[nodiscard]] const std::string& file() const noexcept { return file_; }

  [[noreturn]] void fail(const YAML::Mark& at, const std::string& key, const std::string& value,
                         const std::string& reason) const {
    throw ScenarioError(file_, position_of(at), key, value, reason);
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& reason) const {
    fail(at.Mark(), key, value_text(at), reason);
  }
  void record(const std::string& path, const YAML::Node& node) { marks_[path] = node.Mark(); }
  /// Where path (or its nearest recorded parent) is in the file.
  [[nodiscard]] std::optional<SourcePosition> locate(std::string path) const {
    while (!path.empty()) {
      if (const auto it = marks_.find(path); it != marks_.end()) return position_of(it->second);
      const auto cut = path.find_last_of(".[");
      path.resize(cut == std::string::npos ? 0 : cut);
    }
    return std::nullopt;
  }

  [[nodiscard]] std::string scalar(const YAML::Node& node, const std::string& key, std::string_view what) const {
    if (!node.IsScalar()) fail(node, key, fmt::format("expected {}, got {}", what, kind_of(node)));
    if (!is_utf8(node.Scalar())) fail(node.Mark(), key, core::escaped(node.Scalar(), true), "not valid UTF-8");
    return node.Scalar();
  }
  /// A plain (unquoted) scalar, for numbers and flags: "1.5" in quotes is a string, not a number.
  [[nodiscard]] std::string plain(const YAML::Node& node, const std::string& key, std::string_view what) const {
    std::string text = scalar(node, key, what);
    if (node.Tag() != "?") fail(node, key, fmt::format("expected {}, got a quoted or tagged string", what));
    return text;
  }

  [[nodiscard]] double number(const YAML::Node& node, const std::string& key) const {
    const std::string text = plain(node, key, "a number");
    static const std::set<std::string> yaml_non_finite = {".inf", ".Inf", ".INF", "+.inf", "+.Inf",
                                                          "+.INF", "-.inf", "-.Inf", "-.INF", ".nan",
                                                          ".NaN", ".NAN"};
    if (yaml_non_finite.count(text)) fail(node, key, "must be finite");
    std::string_view digits = text;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) fail(node, key, "must be finite (outside the range of a double)");
    if (ec != std::errc{} || end != digits.data() + digits.size()) fail(node, key, "expected a number");
    if (!std::isfinite(value)) fail(node, key, "must be finite");
    return value;
  }

  template <class Int>
  [[nodiscard]] Int integer(const YAML::Node& node, const std::string& key) const {
    const std::string text = plain(node, key, "an integer");
    Int value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range) fail(node, key, "integer out of range");
    if (ec != std::errc{} || end != text.data() + text.size()) fail(node, key, "expected an integer");
    return value;
  }

  [[nodiscard]] bool boolean(const YAML::Node& node, const std::string& key) const {
    const std::string text = plain(node, key, "true or false");
    if (text == "true") return true;
    if (text == "false") return false;
    fail(node, key, "expected true or false");
  }

 private:
  std::string file_;
  std::map<std::string, YAML::Mark> marks_;
};

/// The one YAML document of a file: a second document ('---' and anything after it, even a
/// syntax error) is rejected at its line. yaml-cpp errors become ScenarioError at their mark.
[[nodiscard]] YAML::Node load_document(const Context& ctx, const std::string& text);

/// Lists the keys a struct's visit() names (to reject unknown keys before reading any value).
class KeyLister {
 public:
  std::vector<std::string> keys;
  void number(std::string_view k, double&, Need, const FieldDoc& = {}) { keys.emplace_back(k); }
  void vector(std::string_view k, core::Vec3&, Need, const FieldDoc& = {}) { keys.emplace_back(k); }
  void vector_list(std::string_view k, std::vector<core::Vec3>&, Need, const FieldDoc& = {}) { keys.emplace_back(k); }
  void optional_number(std::string_view k, std::optional<double>&, const FieldDoc& = {}) { keys.emplace_back(k); }
  void optional_index(std::string_view k, std::optional<int>&, const FieldDoc& = {}) { keys.emplace_back(k); }
  void flag(std::string_view k, bool&, Need, const FieldDoc& = {}) { keys.emplace_back(k); }
  void optional_flag(std::string_view k, std::optional<bool>&) { keys.emplace_back(k); }
  void text(std::string_view k, std::string&, Need) { keys.emplace_back(k); }
  void choice(std::string_view k, int&, std::span<const std::string_view>, Need, const FieldDoc& = {}) {
    keys.emplace_back(k);
  }
  void count(std::string_view k, std::uint64_t&, Need) { keys.emplace_back(k); }
  template <class T>
  void optional_section(std::string_view k, std::optional<T>&, const FieldDoc& = {}) {
    keys.emplace_back(k);
  }
};

/// Reads one YAML mapping into a struct through its visit() (the visitor protocol of fields.hpp).
class MapReader {
 public:
  MapReader(Context& ctx, const YAML::Node& map, std::string section)
      : ctx_(ctx), map_(map), prefix_(section.empty() ? "" : section + ".") {
    if (!map.IsMap()) ctx.fail(map, section, fmt::format("expected a mapping, got {}", kind_of(map)));
    if (!section.empty()) ctx.record(section, map);
  }

  /// Rejects duplicate keys and keys not in known (+ extra), naming the known ones.
  void check_keys(std::vector<std::string> known) const {
    std::set<std::string> seen;
    for (auto it = map_.begin(); it != map_.end(); ++it) {
      const std::string key = ctx_.scalar(it->first, prefix_, "a key");
      if (!seen.insert(key).second) ctx_.fail(it->first.Mark(), path(key), value_text(it->second), "duplicate key");
      if (std::find(known.begin(), known.end(), key) == known.end())
        ctx_.fail(it->first.Mark(), path(key), value_text(it->second), fmt::format("unknown key (known: {})", joined(known)));
    }
  }
  /// Checks the keys, then reads every field of t; extra_keys are keys the caller reads itself.
  template <class T>
  void read(T& t, const std::vector<std::string>& extra_keys = {}) {
    KeyLister lister;
    T scratch = t;
    scratch.visit(lister);
    lister.keys.insert(lister.keys.end(), extra_keys.begin(), extra_keys.end());
    check_keys(lister.keys);
    t.visit(*this);
  }

  /// The value at key, or none when absent and optional; fails when absent and required.
  std::optional<YAML::Node> get(std::string_view key, Need need) {
    const YAML::Node node = map_[std::string(key)];
    if (!node.IsDefined()) {
      if (need == Need::required) ctx_.fail(map_.Mark(), path(key), "", "missing required key");
      return std::nullopt;
    }
    ctx_.record(path(key), node);
    return node;
  }
  [[nodiscard]] std::string path(std::string_view key) const { return prefix_ + std::string(key); }

  /// A number, checked against doc's range at its node (a struct's validate() may add rules).
  void number(std::string_view key, double& out, Need need, const FieldDoc& doc = {}) {
    if (const auto n = get(key, need)) {
      out = ctx_.number(*n, path(key));
      if (!doc.range.contains(out)) ctx_.fail(*n, path(key), doc.range.rule());
    }
  }
  void vector(std::string_view key, core::Vec3& out, Need need, const FieldDoc& doc = {}) {
    const auto n = get(key, need);
    if (!n) return;
    if (!n->IsSequence() || n->size() != 3)
      ctx_.fail(*n, path(key), fmt::format("expected a sequence of three numbers [x, y, z], got {}", kind_of(*n)));
    for (std::size_t i = 0; i < 3; ++i) {
      const std::string element = fmt::format("{}[{}]", path(key), i);
      ctx_.record(element, (*n)[i]);
      out[static_cast<int>(i)] = ctx_.number((*n)[i], element);
      if (!doc.range.contains(out[static_cast<int>(i)])) ctx_.fail((*n)[i], element, doc.range.rule());
    }
  }
  void vector_list(std::string_view key, std::vector<core::Vec3>& out, Need need, const FieldDoc& = {}) {
    const auto n = get(key, need);
    if (!n) return;
    if (!n->IsSequence())
      ctx_.fail(*n, path(key), fmt::format("expected a sequence of [x, y, z] points, got {}", kind_of(*n)));
    out.assign(n->size(), core::Vec3::Zero());
    for (std::size_t k = 0; k < n->size(); ++k) {
      const std::string point = fmt::format("{}[{}]", path(key), k);
      const YAML::Node p = (*n)[k];
      ctx_.record(point, p);
      if (!p.IsSequence() || p.size() != 3)
        ctx_.fail(p, point, fmt::format("expected a sequence of three numbers [x, y, z], got {}", kind_of(p)));
      for (std::size_t i = 0; i < 3; ++i) {
        const std::string element = fmt::format("{}[{}]", point, i);
        ctx_.record(element, p[i]);
        out[k][static_cast<int>(i)] = ctx_.number(p[i], element);
      }
    }
  }
  void optional_number(std::string_view key, std::optional<double>& out, const FieldDoc& = {}) {
    if (const auto n = get(key, Need::optional)) out = ctx_.number(*n, path(key));
  }
  void optional_index(std::string_view key, std::optional<int>& out, const FieldDoc& = {}) {
    if (const auto n = get(key, Need::optional)) out = ctx_.integer<int>(*n, path(key));
  }
  void flag(std::string_view key, bool& out, Need need, const FieldDoc& = {}) {
    if (const auto n = get(key, need)) out = ctx_.boolean(*n, path(key));
  }
  void optional_flag(std::string_view key, std::optional<bool>& out) {
    if (const auto n = get(key, Need::optional)) out = ctx_.boolean(*n, path(key));
  }
  /// One line of text: a control character (a newline, a tab, ESC) is refused, as every text here
  /// becomes a title, a table cell or a plot script's string. The line break a folded or literal
  /// block (`>`, `|`) ends with is dropped first, so `description: >` over several lines is one line.
  void text(std::string_view key, std::string& out, Need need) {
    const auto n = get(key, need);
    if (!n) return;
    out = ctx_.scalar(*n, path(key), "text");
    while (!out.empty() && out.back() == '\n') out.pop_back();
    if (std::any_of(out.begin(), out.end(), core::is_control_character))
      ctx_.fail(n->Mark(), path(key), core::shown(out), "contains a control character (a newline, tab or escape): text here is one line");
  }
  void choice(std::string_view key, int& index, std::span<const std::string_view> names, Need need,
              const FieldDoc& = {}) {
    const auto n = get(key, need);
    if (!n) return;
    const std::string text = ctx_.scalar(*n, path(key), "a name");
    const auto it = std::find(names.begin(), names.end(), text);
    if (it == names.end())
      ctx_.fail(*n, path(key), fmt::format("must be one of: {}", joined(std::vector<std::string>(names.begin(), names.end()))));
    index = static_cast<int>(it - names.begin());
  }
  void count(std::string_view key, std::uint64_t& out, Need need) {
    const auto n = get(key, need);
    if (!n) return;
    if (!n->Scalar().empty() && n->Scalar().front() == '-') ctx_.fail(*n, path(key), "must be >= 0");
    out = ctx_.integer<std::uint64_t>(*n, path(key));
  }
  template <class T>
  void optional_section(std::string_view key, std::optional<T>& out, const FieldDoc& = {}) {
    if (const auto n = get(key, Need::optional)) {
      T section{};
      MapReader(ctx_, *n, path(key)).read(section);
      out = std::move(section);
    }
  }
  template <class T>
  void section(std::string_view key, T& out, Need need) {
    if (const auto n = get(key, need)) MapReader(ctx_, *n, path(key)).read(out);
  }
  /// A mapping whose "type" key picks the alternative of Variant.
  template <class Variant>
  void typed(const YAML::Node& node, const std::string& section, Variant& out) {
    MapReader reader(ctx_, node, section);
    const auto type_node = reader.get("type", Need::required);
    const std::string type = ctx_.scalar(*type_node, reader.path("type"), "a type name");
    if (!emplace_type(out, type))
      ctx_.fail(*type_node, reader.path("type"), fmt::format("unknown type (known: {})", joined(type_names<Variant>())));
    std::visit([&](auto& alt) { reader.read(alt, {"type"}); }, out);
  }

 private:
  Context& ctx_;
  YAML::Node map_;
  std::string prefix_;
};

}  // namespace quadfault::faults::yaml
