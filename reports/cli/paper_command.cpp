// `quadfault paper`: the main job: the paper's catalog with DOB, BS and high-integral BS (and the
// baselines as extra rows), the comparison report against the paper's figures, and the paper
// matrix's gates.
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "matrix_flow.hpp"
#include "quadfault/matrix/progress.hpp"
#include "quadfault/reports/atomic_file.hpp"

namespace quadfault::cli {

namespace {
struct PaperOptions {
  std::string out = "report";
  int threads = 0;
  bool no_resume = false;
};
/// The benchmark table (scripts/setup.sh bench writes OUT/bench/bench.md) joins the report's index.
void link_benchmarks(const std::filesystem::path& out) {
  if (!std::filesystem::exists(out / "bench" / "bench.md")) return;
  const std::string index = reports::read_file(out / "index.md").value_or("");
  reports::write_file_atomically(out / "index.md", index + "\n## Benchmarks\n\n- [Controller and plant step costs](bench/bench.md)\n");
}

}  // namespace

Action add_paper_command(CLI::App& app) {
  auto opt = std::make_shared<PaperOptions>();
  CLI::App* cmd = app.add_subcommand("paper", "Fly the paper's catalog with dob, bs and bs-hi (and the baselines pid, se3, indi) and write the comparison report");
  cmd->add_option("-o,--out", opt->out, "Report folder")->capture_default_str();
  cmd->add_option("-j,--threads", opt->threads, "Worker threads (0: the machine's cores)")
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
  cmd->add_flag("--no-resume", opt->no_resume, "Fly every cell again even if its result is on disk");
  return [opt] {
    MatrixRunRequest request;
    request.matrix_file = paper_matrix_file();
    request.options.out_dir = opt->out;
    request.options.threads = opt->threads;
    request.options.resume = !opt->no_resume;
    request.options.progress_bar = matrix::Progress::stderr_is_terminal();
    const int code = run_matrix(request);
    link_benchmarks(opt->out);
    return code;
  };
}

}  // namespace quadfault::cli
