#include "quadfault/reports/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <fstream>
#include <iterator>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace quadfault::reports {
namespace {

[[noreturn]] void fail(std::string_view what, const std::filesystem::path& path, int error) {
  throw std::runtime_error(fmt::format("{} '{}': {}", what, path.string(), std::strerror(error)));
}

/// Writes all of `contents` to the open descriptor and syncs it; returns 0 or the errno.
int write_and_sync(int fd, std::string_view contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return ::fsync(fd) == 0 ? 0 : errno;
}

/// Why commit_file could not rename a file over `path` (absolute), which exists: rename(2) cannot
/// replace a folder, nor, in a sticky folder (/tmp), another user's file unless this process owns
/// the folder or is root (CAP_FOWNER). nullopt when nothing is there or it can be replaced.
std::optional<std::string> why_irreplaceable(const std::filesystem::path& path) {
  struct stat target {};
  if (::lstat(path.c_str(), &target) != 0) return std::nullopt;
  if (S_ISDIR(target.st_mode)) return fmt::format("'{}' is a folder, where a file is to be written", path.string());
  struct stat dir {};
  if (::stat(path.parent_path().c_str(), &dir) != 0 || (dir.st_mode & S_ISVTX) == 0) return std::nullopt;
  const uid_t me = ::geteuid();
  if (me == 0 || target.st_uid == me || dir.st_uid == me) return std::nullopt;
  return fmt::format("cannot replace '{}': it belongs to another user (uid {}) and its folder '{}' is sticky",
                     path.string(), target.st_uid, path.parent_path().string());
}

}  // namespace

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  static std::atomic<unsigned long long> counter{0};
  return std::filesystem::path(fmt::format("{}.tmp-{}-{}", path.string(), ::getpid(), counter.fetch_add(1)));
}

void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(fmt::format("cannot rename '{}' to '{}': {}", temporary.string(), path.string(), reason));
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  if (path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) fail("cannot create the directory of", path, ec.value());
  }
  const std::filesystem::path temporary = temporary_path_for(path);
  // O_NOFOLLOW: a symlink planted under the temporary's name is not followed to its target.
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) fail("cannot create", temporary, errno);
  const int write_error = write_and_sync(fd, contents);
  const int close_error = ::close(fd) == 0 ? 0 : errno;
  if (write_error != 0 || close_error != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    fail("cannot write", temporary, write_error != 0 ? write_error : close_error);
  }
  commit_file(temporary, path);
}

std::optional<std::string> why_unwritable(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  if (ec) return fmt::format("'{}': {}", path.string(), ec.message());
  if (const auto reason = why_irreplaceable(absolute)) return reason;
  fs::path dir = absolute.parent_path();
  // status() takes a path through a missing folder or through a file for not found (ENOENT, ENOTDIR).
  fs::file_status status = fs::status(dir, ec);
  while (!fs::exists(status) && dir.has_relative_path()) {
    // A symlink to nothing stands where a folder would be made: create_directories fails on it.
    if (fs::is_symlink(fs::symlink_status(dir, ec)))
      return fmt::format("'{}' is a symlink to '{}', which does not exist", dir.string(), fs::read_symlink(dir, ec).string());
    dir = dir.parent_path();
    status = fs::status(dir, ec);
  }
  if (!fs::is_directory(status)) return fmt::format("'{}' is not a folder", dir.string());
  const fs::path probe = temporary_path_for(dir / ".quadfault-probe");
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return fmt::format("cannot create a file in '{}': {}", dir.string(), std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
  return std::nullopt;
}

std::optional<std::string> why_folder_unusable(const std::filesystem::path& dir) {
  return why_unwritable(dir / ".quadfault-probe");  // a name no writer uses
}

std::optional<std::string> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::optional<std::string> why_any_unwritable(const std::filesystem::path& dir, std::span<const std::string_view> names) {
  for (const std::string_view name : names)
    if (auto reason = why_unwritable(dir / name)) return reason;
  return std::nullopt;
}

std::optional<std::string> why_any_unwritable(const std::filesystem::path& dir, std::initializer_list<std::string_view> names) {
  return why_any_unwritable(dir, std::span<const std::string_view>(names.begin(), names.size()));
}

}  // namespace quadfault::reports
