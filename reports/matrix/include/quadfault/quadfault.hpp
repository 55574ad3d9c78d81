#pragma once
// quadfault's public surface in one include: what a user calls to register a controller, read a
// scenario, fly and judge it, and run a fault matrix. Everything else is reachable through these
// headers but is implementation.
//
// Fly and judge one scenario:
//   const auto scenario = quadfault::faults::parse_scenario_file("faults/catalog/fig7b.yaml");
//   const auto judged = quadfault::matrix::fly_and_judge(scenario, "dob", quadfault::core::default_gains("dob"),
//                                                        /*paired=*/false);
//   judged.step.sse_abs_pct   // a reports::Metric: value() when ok(), else status() says why
//
// Run a matrix: parse_matrix_file, expand, run_cell (one cell) or run_cells (all, with resume).

#include "quadfault/core/controller.hpp"           // the controller interfaces
#include "quadfault/core/controller_registry.hpp"  // register_controller, default_gains, make_controller
#include "quadfault/core/gain_set.hpp"
#include "quadfault/core/types.hpp"                // measurements, references, commands
#include "quadfault/faults/catalog.hpp"            // load_catalog
#include "quadfault/faults/scenario_parser.hpp"    // parse_scenario_file, parse_scenario_text
#include "quadfault/matrix/cell_runner.hpp"        // run_cell
#include "quadfault/matrix/cells.hpp"              // expand
#include "quadfault/matrix/flight_judge.hpp"       // fly_and_judge
#include "quadfault/matrix/matrix_parser.hpp"      // parse_matrix_file
#include "quadfault/matrix/runner.hpp"             // run_cells
#include "quadfault/reports/metrics.hpp"           // FlightMetrics, Metric
