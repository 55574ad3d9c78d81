// reports::why_unwritable on a path that exists: a folder there cannot be replaced by a file, nor can
// another user's file in a sticky folder (rename(2) refuses both, EISDIR and EPERM); a file of one's
// own can. And write_report's own check covers its fixed files and folders.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "quadfault/reports/atomic_file.hpp"
#include "quadfault/reports/report.hpp"

namespace quadfault::reports {
namespace {

namespace fs = std::filesystem;

/// A fresh folder under /tmp with the given mode (mkdtemp, so parallel tests never share it).
fs::path scratch_folder(mode_t mode) {
  std::string name = (fs::temp_directory_path() / "quadfault-output-check-XXXXXX").string();
  if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  fs::permissions(name, static_cast<fs::perms>(mode));
  return name;
}

void touch(const fs::path& file) { std::ofstream(file) << "x"; }

/// The message for a folder where a file is to be written.
std::string folder_there(const fs::path& path) {
  return fmt::format("'{}' is a folder, where a file is to be written", path.string());
}

TEST(WhyUnwritable, AFolderWhereTheFileGoesIsNamed) {
  const fs::path dir = scratch_folder(0755);
  fs::create_directory(dir / "summary.md");
  const auto reason = why_unwritable(dir / "summary.md");
  ASSERT_TRUE(reason.has_value());
  EXPECT_EQ(*reason, folder_there(dir / "summary.md"));
  // Write it anyway: rename(2) refuses to put a file over a folder (the late failure this check
  // moves before the flight).
  EXPECT_THROW(write_file_atomically(dir / "summary.md", "x"), std::runtime_error);
  fs::remove_all(dir);
}

TEST(WhyUnwritable, OnesOwnFileOrASymlinkIsReplaceable) {
  const fs::path dir = scratch_folder(01777);
  touch(dir / "mine.csv");
  fs::create_directory_symlink(dir, dir / "link");  // rename replaces the link, not its target
  EXPECT_EQ(why_unwritable(dir / "mine.csv"), std::nullopt);
  EXPECT_EQ(why_unwritable(dir / "link"), std::nullopt);
  fs::remove_all(dir);
}

// Root owns the file and the sticky folder; a child that has become `nobody` (uid 65534) may create
// files there but may not replace root's: the check says so, and the write it predicts fails.
// Needs root to make a file of another user; the fresh machine and CI run as root.
TEST(WhyUnwritable, AnotherUsersFileInAStickyFolderIsNamed) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to own a file that another user then meets";
  const fs::path dir = scratch_folder(01777);
  touch(dir / "trace.csv");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    constexpr uid_t kNobody = 65534;
    if (::setresgid(kNobody, kNobody, kNobody) != 0 || ::setresuid(kNobody, kNobody, kNobody) != 0) ::_exit(10);
    const auto reason = why_unwritable(dir / "trace.csv");
    const std::string expected = fmt::format(
        "cannot replace '{}': it belongs to another user (uid 0) and its folder '{}' is sticky",
        (dir / "trace.csv").string(), dir.string());
    if (reason != expected) ::_exit(11);
    if (why_unwritable(dir / "new.csv")) ::_exit(12);  // a new file of its own is fine
    try {
      write_file_atomically(dir / "trace.csv", "y");
      ::_exit(13);
    } catch (const std::runtime_error&) {
    }
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  // 10: could not become nobody; 11: wrong or no reason; 12: a new file refused; 13: the write passed.
  EXPECT_EQ(WEXITSTATUS(status), 0);
  fs::remove_all(dir);
}

TEST(WhyReportUnwritable, NamesAFileWhereItsPlotsFolderGoes) {
  const fs::path dir = scratch_folder(0755);
  EXPECT_EQ(why_report_unwritable(dir / "report"), std::nullopt);  // nothing there yet
  fs::create_directory(dir / "report");
  touch(dir / "report" / "plots");
  EXPECT_EQ(why_report_unwritable(dir / "report"), fmt::format("'{}' is not a folder", (dir / "report" / "plots").string()));
  fs::remove(dir / "report" / "plots");
  fs::create_directory(dir / "report" / "index.md");
  EXPECT_EQ(why_report_unwritable(dir / "report"), folder_there(dir / "report" / "index.md"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadfault::reports
