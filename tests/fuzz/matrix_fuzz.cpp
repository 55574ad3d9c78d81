// libFuzzer target: the matrix reader (issue 11). The input is written to reports/matrices/fuzz.yaml
// of a scratch tree whose faults/ links to the source tree's, so that the catalogs' relative paths
// (../../faults/catalog, ../../faults/tracking) resolve as they do for the matrices in the tree.
// Parsing and expanding it into cells must either succeed or raise ScenarioError (a located
// bad-input error). A matrix that parses must also set up every cell (the matrix validates every
// cell before it writes anything): each cell's FlightModel validates on the cell's plant and its
// controller variant builds. Anything else (another exception, a crash, a sanitizer report) aborts.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/scenario_error.hpp"
#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/matrix/cells.hpp"
#include "quadfault/matrix/matrix_parser.hpp"

namespace {

namespace fs = std::filesystem;

/// The scratch tree (made once per process) and the matrix file in it.
fs::path scratch_matrix_file() {
  const fs::path root = fs::temp_directory_path() / ("quadfault-matrix-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(root / "reports" / "matrices");
  const fs::path faults = root / "faults";
  std::error_code ec;
  if (!fs::is_symlink(faults, ec)) fs::create_directory_symlink(fs::path(QUADFAULT_SOURCE_DIR) / "faults", faults);
  return root / "reports" / "matrices" / "fuzz.yaml";
}

/// The most cells set up per input (a range sweep may expand to 10000 values per scenario).
constexpr std::size_t kMaxCellsChecked = 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quadfault;
  static const fs::path file = scratch_matrix_file();
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  matrix::MatrixSpec spec;  // outlives the cells: they point at its controller variants
  std::vector<matrix::Cell> cells;
  try {
    spec = matrix::parse_matrix_file(file, fs::path(QUADFAULT_SOURCE_DIR) / "faults" / "catalog");
    cells = matrix::expand(spec);
  } catch (const faults::ScenarioError&) {
    return 0;  // rejected with a located message: the promised behaviour
  }
  try {
    for (std::size_t i = 0; i < cells.size() && i < kMaxCellsChecked; ++i) {
      const matrix::Cell& cell = cells[i];
      plant::FlightModel model = faults::make_flight_model(cell.flown);
      model.plant = cell.plant;
      model.validate();
      (void)core::make_controller(cell.variant->base, cell.variant->resolved.value(), model.vehicle);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "accepted by the matrix reader, a cell's set-up throws: %s\n", e.what());
    std::abort();
  }
  return 0;
}
