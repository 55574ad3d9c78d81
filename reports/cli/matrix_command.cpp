// `quadfault matrix run|merge|cells`: the fault matrix for CI (issue 6).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "matrix_flow.hpp"
#include "output_paths.hpp"
#include "quadfault/matrix/aggregate.hpp"
#include "quadfault/matrix/matrix_parser.hpp"
#include "quadfault/matrix/merge.hpp"
#include "quadfault/matrix/progress.hpp"

namespace quadfault::cli {

namespace {

struct MatrixOptions {
  std::string file, out = "matrix-out", catalog, shard, plant;
  int threads = 0;
  bool no_resume = false;
  std::vector<std::string> shard_dirs;
};

void add_common(CLI::App* cmd, MatrixOptions& opt) {
  cmd->add_option("matrix", opt.file, "Matrix YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--catalog", opt.catalog,
                  "Scenario catalog folder, instead of the file's `catalog:` (default: the file's, else the built-in faults/catalog)")
      ->check(non_empty());
  cmd->add_option("--plant", opt.plant, "bullet or reference (the fast RK4 plant): instead of the file's `plant:`")
      ->check(CLI::IsMember({"bullet", "reference"}));
}

/// run and merge write a folder; cells only prints, so it takes no -o.
void add_out(CLI::App* cmd, MatrixOptions& opt) {
  cmd->add_option("-o,--out", opt.out, "Output folder")->capture_default_str();
}

std::optional<plant::PlantKind> plant_choice(const MatrixOptions& opt) {
  if (opt.plant.empty()) return std::nullopt;
  return opt.plant == "reference" ? plant::PlantKind::reference : plant::PlantKind::bullet;
}

int run(const MatrixOptions& opt) {
  MatrixRunRequest request;
  request.matrix_file = opt.file;
  request.catalog = opt.catalog;
  request.plant = plant_choice(opt);
  request.options.out_dir = opt.out;
  request.options.threads = opt.threads;
  request.options.resume = !opt.no_resume;
  request.options.progress_bar = matrix::Progress::stderr_is_terminal();
  if (!opt.shard.empty()) {
    try {
      request.options.shard = matrix::parse_shard(opt.shard);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  return run_matrix(request);
}

int merge(const MatrixOptions& opt) {
  const matrix::MatrixSpec spec = load_matrix(opt.file, opt.catalog, plant_choice(opt));
  const auto cells = matrix::expand(spec);
  std::vector<std::filesystem::path> dirs(opt.shard_dirs.begin(), opt.shard_dirs.end());
  std::vector<std::filesystem::path> inputs = dirs;
  inputs.emplace_back(opt.file);
  inputs.push_back(spec.catalog_dir);
  check_output_dir("--out", opt.out, inputs);
  const auto merge_error = [](const matrix::MergeError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  };
  try {
    (void)matrix::check_shards(spec, cells, dirs);  // every check before the folder is created
  } catch (const matrix::MergeError& e) {
    return merge_error(e);
  }
  const matrix::OutputLock lock = lock_output(opt.out, inputs);
  matrix::check_no_other_matrix(spec, opt.out);
  matrix::check_outputs_writable(spec, opt.out);
  matrix::remove_temporary_files(opt.out);
  try {
    matrix::merge_shards(spec, cells, dirs, opt.out);
  } catch (const matrix::MergeError& e) {
    return merge_error(e);
  }
  return finish_matrix(spec, cells, opt.out, opt.threads);
}

int list_cells(const MatrixOptions& opt) {
  const matrix::MatrixSpec spec = load_matrix(opt.file, opt.catalog, plant_choice(opt));
  for (const auto& cell : matrix::expand(spec)) std::cout << cell.id << "\n";
  return kExitOk;
}

}  // namespace

Action add_matrix_command(CLI::App& app) {
  auto opt = std::make_shared<MatrixOptions>();
  CLI::App* cmd = app.add_subcommand("matrix", "Run a fault matrix with gates (exit 0 gates hold, 1 a gate fails, 2 bad input, 3 internal error)");
  cmd->require_subcommand(1);
  CLI::App* run_cmd = cmd->add_subcommand("run", "Run every cell (or one shard), then write tables, gates and JUnit XML");
  add_common(run_cmd, *opt);
  add_out(run_cmd, *opt);
  run_cmd->add_option("-j,--threads", opt->threads, "Worker threads for the cells and the plots (0: the machine's cores)")
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
  run_cmd->add_option("--shard", opt->shard, "Run only slice K of N (K/N, 1-based); merge the slices with `matrix merge`");
  run_cmd->add_flag("--no-resume", opt->no_resume, "Fly every cell again even if its result is on disk");
  CLI::App* merge_cmd = cmd->add_subcommand("merge", "Check shard outputs are complete and disjoint, merge them, write the outputs");
  add_common(merge_cmd, *opt);
  add_out(merge_cmd, *opt);
  merge_cmd->add_option("shards", opt->shard_dirs, "Output folders of the shard runs")->required();
  merge_cmd->add_option("-j,--threads", opt->threads, "Worker threads for the plots (0: the machine's cores)")
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
  CLI::App* cells_cmd = cmd->add_subcommand("cells", "List the cell ids the matrix expands to");
  add_common(cells_cmd, *opt);
  return [opt, run_cmd, merge_cmd] {
    if (run_cmd->parsed()) return run(*opt);
    if (merge_cmd->parsed()) return merge(*opt);
    return list_cells(*opt);
  };
}

}  // namespace quadfault::cli
