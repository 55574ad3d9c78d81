#include "quadfault/matrix/output_lock.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

namespace quadfault::matrix {

OutputLock::OutputLock(const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw OutputUnusable(fmt::format("cannot create the output folder '{}': {}", out_dir.string(), ec.message()));
  const std::filesystem::path file = out_dir / kOutputLockName;
  // Not through a symlink (it would create or lock a file outside the folder), and a regular file
  // only (a FIFO or /dev/null "locks" nothing): O_NONBLOCK keeps a FIFO from blocking the open.
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
  if (fd_ < 0) throw OutputUnusable(fmt::format("cannot create '{}': {}", file.string(), std::strerror(errno)));
  struct stat status {};
  if (::fstat(fd_, &status) != 0 || !S_ISREG(status.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw OutputUnusable(fmt::format("'{}' is not a regular file; remove it", file.string()));
  }
  struct flock lock {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  if (::fcntl(fd_, F_SETLK, &lock) == 0) return;
  const int error = errno;
  struct flock holder {};
  holder.l_type = F_WRLCK;
  holder.l_whence = SEEK_SET;
  const bool known = ::fcntl(fd_, F_GETLK, &holder) == 0 && holder.l_type != F_UNLCK;
  ::close(fd_);
  fd_ = -1;
  if (error != EACCES && error != EAGAIN)
    throw std::runtime_error(fmt::format("cannot lock '{}': {}", file.string(), std::strerror(error)));
  throw OutputBusy(fmt::format("output folder '{}' is in use by another quadfault run ({}); wait for it or "
                               "choose another --out", out_dir.string(),
                               known ? fmt::format("pid {}", holder.l_pid) : std::string("pid unknown")));
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace quadfault::matrix
