#pragma once
// The one field mechanism: how a parameter struct names its fields, once, for every reader of them
// (controller gains: set-by-name, validation, `quadfault list gains`; fault and scenario sections:
// the YAML parser, the sweep setter, the parameter listing). A struct exposes
//   template <class V> void visit(V& v) {
//     v.number("c1p_per_s", c1p_per_s, Need::optional, {"1/s", Range::positive(), "c1p of eq 15"});
//     ...
//   }
// and every visitor implements the methods below; the key is the name a user writes (a YAML key, a
// `-g KEY=VALUE` key), so the dotted name a sweep uses ("faults[0].mass_kg") is the path of the
// value in the scenario file.
//
// Visitor methods (each visitor implements those its structs call; a FieldDoc argument defaults to {}):
//   number(key, double&, Need, FieldDoc)      a finite number
//   vector(key, Vec3&, Need, FieldDoc)        a sequence of three finite numbers; by name key[i]
//   vector_list(key, std::vector<Vec3>&, Need, FieldDoc)  a sequence of such points; by name key[k][i]
//   optional_number(key, std::optional<double>&)
//   optional_index(key, std::optional<int>&)   a non-negative integer
//   flag(key, bool&, Need) / optional_flag(key, std::optional<bool>&)
//   text(key, std::string&, Need)
//   choice(key, int& index, std::span<const std::string_view> names, Need)   one of the names
//   count(key, std::uint64_t&, Need)           a non-negative integer (the seed)
//   optional_section(key, std::optional<T>&)   a nested mapping of a struct with visit()
// Controller gains structs call number() and vector() only (gain_set.hpp).
#include <limits>
#include <string>
#include <string_view>

namespace quadfault::core {

/// Whether a key must appear in the file; an optional field keeps its in-class default when absent.
enum class Need { required, optional };

/// The valid values of a number: an interval whose ends may be open or infinite.
struct Range {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;

  [[nodiscard]] static constexpr Range any() noexcept { return {}; }
  [[nodiscard]] static constexpr Range positive() noexcept { return {0.0, kInf, true, false}; }
  [[nodiscard]] static constexpr Range non_negative() noexcept { return {0.0, kInf, false, false}; }
  [[nodiscard]] static constexpr Range closed(double lo, double hi) noexcept { return {lo, hi, false, false}; }
  /// (lo, hi]
  [[nodiscard]] static constexpr Range left_open(double lo, double hi) noexcept { return {lo, hi, true, false}; }
  /// [lo, hi)
  [[nodiscard]] static constexpr Range right_open(double lo, double hi) noexcept { return {lo, hi, false, true}; }

  [[nodiscard]] constexpr bool contains(double x) const noexcept {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  /// The rule as the error messages and listings state it: "must be > 0", "must be in [0.001, 1.5]";
  /// empty for any().
  [[nodiscard]] std::string rule() const;
};

/// What a number is: unit ("1/s", "N", "-" for none), valid range, one-line meaning.
struct FieldDoc {
  std::string_view unit;
  Range range;
  std::string_view meaning;
};

/// The shortest text that reads back as the same double ("0.05", "1e-06", "nan").
[[nodiscard]] std::string number_text(double value);

}  // namespace quadfault::core
