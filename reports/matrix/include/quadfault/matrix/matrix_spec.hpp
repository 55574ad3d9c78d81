#pragma once
// A fault matrix: controllers x scenarios x fault severities x seeds, and the gates CI holds it to.
// Parsed from a YAML file of the scenario family (matrix_parser.hpp; format in reports/matrix/README.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/scenario.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::matrix {

/// A registered controller, possibly with gain overrides, under a name of its own.
struct ControllerVariant {
  std::string name;                                   ///< row label and cell-id part, e.g. "dob" or "dob-fast"
  std::string base;                                   ///< registered controller, core::controller_names()
  std::vector<std::pair<std::string, double>> gains;  ///< overrides in file order (core::GainSet names)
  std::optional<core::GainSet> resolved;              ///< base defaults with the overrides applied (set by the parser)
};

/// One swept parameter: a dotted scenario parameter (faults::parameter_names) and its values.
struct Sweep {
  std::string parameter;               ///< e.g. "faults[0].mass_kg"
  std::vector<double> values;          ///< in file order; the severity axis of the robustness curve
  std::vector<std::string> scenarios;  ///< scenario names it applies to; empty: every scenario that has the parameter
};

/// Which cells a gate looks at.
struct GateScope {
  std::vector<std::string> controllers;  ///< variant names; empty: all
  std::vector<std::string> scenarios;    ///< scenario names; empty: all
  bool paper_only = false;               ///< only scenarios that carry the paper's figures
  bool nominal_only = false;             ///< only cells that are not sweep points
};

enum class GateKind {
  threshold,      ///< every scoped cell's metric within [min, max]
  compare,        ///< in every scoped variant, metric(better) <= metric(worse)
  no_divergence,  ///< every scoped cell completes its flight
  no_crash,       ///< no scoped cell ends crashed (plant::FlightOutcome::crashed)
};

struct Gate {
  std::string name;
  GateKind kind = GateKind::threshold;
  std::string metric;              ///< reports::kMetricColumns key (threshold, compare)
  std::optional<double> max, min;  ///< threshold bounds
  std::string better, worse;       ///< compare: controller variant names
  GateScope scope;
};

struct MatrixSpec {
  std::string name;
  std::string source_file;
  std::filesystem::path catalog_dir;         ///< the folder catalog names resolved in (an input: never an output)
  std::vector<faults::Scenario> scenarios;   ///< in file order
  std::vector<ControllerVariant> controllers;///< in file order
  std::vector<Sweep> sweeps;
  std::vector<std::uint64_t> seeds;          ///< empty: each scenario's own seed
  std::vector<Gate> gates;
  bool store_traces = true;                  ///< write each cell's trace CSV (needed for response plots)
  plant::PlantKind plant = plant::PlantKind::bullet;  ///< the plant every cell flies (`plant:`, `matrix run --plant`)
  bool paired = false;                       ///< fly each cell a second time without its faults (issue 14)
  std::string digest;                        ///< hash of the matrix and scenario files and of the library sources: resume only reuses cells of the same digest
};

}  // namespace quadfault::matrix
