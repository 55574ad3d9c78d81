// Text from a scenario file reaches gnuplot scripts as single-quoted strings (titles, keys): no
// text can end the string and run commands of its own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "quadfault/reports/detail/gnuplot.hpp"

namespace quadfault::reports {
namespace {

TEST(GnuplotString, QuotesAreDoubledAndControlCharactersBecomeSpaces) {
  EXPECT_EQ(gnuplot_string("Fig 7a: it's"), "'Fig 7a: it''s'");
  EXPECT_EQ(gnuplot_string("a\nb\rc\td\x1b" "e\x7f"), "'a b c d e '");
}

// A title with a newline and system("...") behind it ran that shell command when gnuplot read the
// script (s12 hunt3 1): gnuplot, as scripts/setup.sh installs it, runs the script here and the
// command's file must not appear.
TEST(GnuplotString, ANewlineInATitleRunsNoCommand) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("quadfault-gnuplot-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path planted = dir / "planted";
  std::ofstream(dir / "t.gp") << "set title " << gnuplot_string("x\nsystem(\"touch " + planted.string() + "\")\n")
                              << "\nset term dumb\nset output '/dev/null'\nplot x\n";
  const auto failure = run_gnuplot("gnuplot", dir, "t.gp");
  EXPECT_FALSE(failure.has_value()) << *failure;
  EXPECT_FALSE(std::filesystem::exists(planted));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace quadfault::reports
