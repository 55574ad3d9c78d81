// dlopen/dlsym (POSIX) behind the checks plugin_loader.hpp lists, in the order a failure can occur.
#include "quadfault/matrix/plugin_loader.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

#include "quadfault/matrix/plugin.hpp"
#include "quadfault/matrix/detail/elf_check.hpp"
#include "quadfault/matrix/detail/sha256.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/detail/shown_text.hpp"
#include "quadfault/core/vehicle_params.hpp"
#include "quadfault/faults/scenario.hpp"

namespace quadfault::matrix {

namespace {

std::vector<LoadedPlugin>& loaded() {
  static std::vector<LoadedPlugin> plugins;
  return plugins;
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw PluginError("plugin " + file.string() + ": " + what);
}

/// What dlerror() last said (it clears it), or empty.
std::string dlerror_text() {
  const char* text = dlerror();
  return text ? text : "";
}

/// The plugin's bytes in an anonymous memory file (memfd_create): the library that is loaded is
/// exactly the bytes that were checked and hashed, and rewriting the file on disk meanwhile (a
/// rebuild during a run) can neither change it nor unmap it under the run (SIGBUS).
class PrivateCopy {
 public:
  PrivateCopy(const std::filesystem::path& file, const std::filesystem::path& canonical)
      : fd_(::memfd_create("quadfault-plugin", MFD_CLOEXEC)) {
    if (fd_ < 0) fail(file, std::string("cannot make a private copy to load: ") + std::strerror(errno));
    // The destructor does not run when the constructor throws: the copy is closed here first.
    const auto give_up = [&](const std::string& why) {
      ::close(fd_);
      fail(file, why);
    };
    std::ifstream in(canonical, std::ios::binary);
    if (!in) give_up("cannot be read");
    std::vector<char> buffer(1 << 16);
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      for (std::streamsize done = 0, n = in.gcount(); done < n;) {
        const ssize_t wrote = ::write(fd_, buffer.data() + done, static_cast<std::size_t>(n - done));
        if (wrote < 0 && errno == EINTR) continue;
        if (wrote <= 0) give_up(std::string("cannot make a private copy to load: ") + std::strerror(errno));
        done += wrote;
      }
    }
    if (in.bad()) give_up("cannot be read");
  }
  ~PrivateCopy() { ::close(fd_); }
  PrivateCopy(const PrivateCopy&) = delete;
  PrivateCopy& operator=(const PrivateCopy&) = delete;
  /// A path of the copy, for dlopen and the checks that read a file.
  [[nodiscard]] std::filesystem::path path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_;
};

const quadfault_plugin_v1& checked_stamp(const std::filesystem::path& file, void* handle) {
  using Entry = const quadfault_plugin_v1* (*)();
  void* symbol = dlsym(handle, QUADFAULT_PLUGIN_ENTRY_NAME);
  if (symbol == nullptr)
    fail(file, "no entry point " QUADFAULT_PLUGIN_ENTRY_NAME " (not a quadfault plugin: define it with QUADFAULT_PLUGIN(), quadfault/matrix/plugin.hpp)");
  const quadfault_plugin_v1* info = reinterpret_cast<Entry>(symbol)();
  if (info == nullptr) fail(file, QUADFAULT_PLUGIN_ENTRY_NAME " returned no plugin description");
  if (info->interface_version != QUADFAULT_PLUGIN_INTERFACE)
    fail(file, "plugin interface " + std::to_string(info->interface_version) + ", this quadfault loads interface " +
                   std::to_string(QUADFAULT_PLUGIN_INTERFACE));
  const std::string version = info->version ? info->version : "";
  const std::string digest = info->source_digest ? info->source_digest : "";
  if (version != QUADFAULT_VERSION || digest != QUADFAULT_SOURCE_DIGEST)
    fail(file, "built against quadfault " + version + " (sources " + digest + "), this is quadfault " QUADFAULT_VERSION
               " (sources " QUADFAULT_SOURCE_DIGEST "): rebuild the plugin against this installation");
  if (info->register_controllers == nullptr) fail(file, "its description has no registration function");
  return *info;
}

/// Each new controller must build from its registered defaults (the only gains every run can use).
void probe_factories(const std::filesystem::path& file, const std::vector<std::string>& names) {
  for (const std::string& name : names)
    if (const auto problem = core::build_problem(name, core::default_gains(name), core::VehicleParams{}))
      fail(file, "controller '" + name + "': its factory throws with the default gains: " + *problem);
}

}  // namespace

LoadedPlugin load_plugin(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  // status() reports a symlink loop or a path through a file as an error, not as "not found".
  if (ec && ec != std::errc::no_such_file_or_directory) fail(file, ec.message());
  if (!std::filesystem::exists(status)) fail(file, "no such file");
  if (!std::filesystem::is_regular_file(status)) fail(file, "not a regular file (a folder, device or FIFO)");
  const std::filesystem::path canonical = std::filesystem::canonical(file, ec);
  for (const LoadedPlugin& p : loaded())
    if (p.file == canonical) return p;
  // Taken before dlopen: a static registration inside it is the plugin's too, and checked as one.
  const std::vector<std::string> before = core::controller_names();
  const PrivateCopy copy(file, canonical);
  // The same bytes by another path (a hard link or a copy) are the same plugin: loaded once.
  const std::string sha256 = sha256_file_hex(copy.path());
  for (const LoadedPlugin& p : loaded())
    if (p.sha256 == sha256) return p;
  if (const std::string problem = detail::elf_problem(copy.path()); !problem.empty()) fail(file, problem);
  // RTLD_NOW: a symbol that does not resolve is an error here, not a crash in flight. A static
  // ControllerRegistration in the plugin runs inside dlopen: its error is kept, and reported below.
  const core::StaticRegistrationErrors static_registration;
  void* handle = dlopen(copy.path().c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!static_registration.first().empty())
    fail(file, static_registration.first() + " (by a static ControllerRegistration: register in QUADFAULT_PLUGIN())");
  if (handle == nullptr) {
    std::string why = dlerror_text();
    if (why.empty()) why = "dlopen failed";
    // dlerror names the private copy: name the file.
    for (std::size_t at; (at = why.find(copy.path().string())) != std::string::npos;)
      why.replace(at, copy.path().string().size(), canonical.string());
    fail(file, "cannot be loaded: " + why +
                   " (a plugin resolves quadfault's symbols against the executable: link the executable with "
                   "quadfault_enable_plugins() and the plugin with quadfault::plugin only)");
  }
  // The handle is never closed: the controllers' code lives in it for the rest of the process.
  const quadfault_plugin_v1& info = checked_stamp(file, handle);
  if (const char* error = info.register_controllers()) fail(file, error);
  LoadedPlugin plugin{canonical, sha256, {}};
  for (const std::string& name : core::controller_names())
    if (!std::binary_search(before.begin(), before.end(), name)) plugin.controllers.push_back(name);
  if (plugin.controllers.empty()) fail(file, "registered no controller");
  probe_factories(file, plugin.controllers);
  loaded().push_back(plugin);
  return plugin;
}

void load_plugins(const std::vector<std::filesystem::path>& files) {
  for (const auto& file : files) (void)load_plugin(file);
}

const std::vector<LoadedPlugin>& loaded_plugins() noexcept { return loaded(); }

}  // namespace quadfault::matrix
