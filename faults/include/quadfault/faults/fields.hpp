#pragma once
// How a parameter struct names its fields, once, for the parser (faults/src/scenario_parser.cpp),
// the sweep setter (scenario_parameters.hpp) and the parameter listing. A struct exposes
//   template <class V> void visit(V& v) { v.number("mass_kg", mass_kg, Need::required); ... }
// and every visitor implements the methods below; the key is the YAML key, so the dotted name a
// sweep uses ("faults[0].mass_kg") is the path of the value in the scenario file.
namespace quadfault::faults {

/// Whether a key must appear in the file; an optional field keeps its in-class default when absent.
enum class Need { required, optional };

// Visitor methods (each visitor implements all of them):
//   number(key, double&, Need)                 a finite number
//   vector(key, core::Vec3&, Need)             a sequence of three finite numbers; sweeps use key[i]
//   optional_number(key, std::optional<double>&)
//   optional_index(key, std::optional<int>&)   a non-negative integer
//   flag(key, bool&, Need) / optional_flag(key, std::optional<bool>&)
//   text(key, std::string&, Need)
//   choice(key, int& index, std::span<const std::string_view> names, Need)   one of the names
//   count(key, std::uint64_t&, Need)           a non-negative integer (the seed)
//   optional_section(key, std::optional<T>&)   a nested mapping of a struct with visit()

}  // namespace quadfault::faults
