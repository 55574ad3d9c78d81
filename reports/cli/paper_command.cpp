// `quadfault paper`: the main job: the paper's catalog with DOB, BS and high-integral BS, the
// comparison report against the paper's figures, and the paper matrix's gates.
#include <memory>

#include "commands.hpp"
#include "matrix_flow.hpp"
#include "quadfault/matrix/progress.hpp"

namespace quadfault::cli {

namespace {
struct PaperOptions {
  std::string out = "report";
  int threads = 0;
  bool no_resume = false;
};
}  // namespace

const char* default_catalog_dir() noexcept { return QUADFAULT_CATALOG_DIR; }

Action add_paper_command(CLI::App& app) {
  auto opt = std::make_shared<PaperOptions>();
  CLI::App* cmd = app.add_subcommand("paper", "Fly the paper's catalog with dob, bs and bs-hi and write the comparison report");
  cmd->add_option("-o,--out", opt->out, "Report folder")->capture_default_str();
  cmd->add_option("-j,--threads", opt->threads, "Worker threads (0: the machine's cores)")->capture_default_str();
  cmd->add_flag("--no-resume", opt->no_resume, "Fly every cell again even if its result is on disk");
  return [opt] {
    MatrixRunRequest request;
    request.matrix_file = QUADFAULT_PAPER_MATRIX;
    request.options.out_dir = opt->out;
    request.options.threads = opt->threads;
    request.options.resume = !opt->no_resume;
    request.options.progress_bar = matrix::Progress::stderr_is_terminal();
    return run_matrix(request);
  };
}

}  // namespace quadfault::cli
