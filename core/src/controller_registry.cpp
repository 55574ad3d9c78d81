#include "quadfault/core/controller_registry.hpp"

#include "quadfault/core/detail/shown_text.hpp"
#include "quadfault/core/names.hpp"

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace quadfault::core {

namespace {

struct Entry {
  ControllerInfo info;
  GainSet defaults;
  ControllerFactory factory;
};

/// The registry; a function-local static so that registrations from any translation unit's static
/// initialisation find it constructed. The mutex covers run-time registration (plugins).
struct Registry {
  std::mutex mutex;
  std::map<std::string, Entry, std::less<>> entries;
};

Registry& registry() {
  static Registry r;
  return r;
}

const Entry& find(std::string_view name) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  if (const auto it = r.entries.find(name); it != r.entries.end()) return it->second;
  std::string known;
  for (const auto& [n, e] : r.entries) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown controller '" + std::string(name) + "' (known: " + known + ")");
}

/// While a plugin loads: the first static registration error (plugins load on one thread, before
/// anything flies).
struct PluginLoading {
  bool active = false;
  std::string first_error;
};
PluginLoading& plugin_loading() {
  static PluginLoading state;
  return state;
}

}  // namespace

bool defer_static_registration_error(const std::string& message) {
  PluginLoading& state = plugin_loading();
  if (!state.active) return false;
  if (state.first_error.empty()) state.first_error = message;
  return true;
}

StaticRegistrationErrors::StaticRegistrationErrors() { plugin_loading() = PluginLoading{true, {}}; }
StaticRegistrationErrors::~StaticRegistrationErrors() { plugin_loading().active = false; }
const std::string& StaticRegistrationErrors::first() const noexcept { return plugin_loading().first_error; }

void register_controller(ControllerInfo info, GainSet defaults, ControllerFactory factory) {
  if (const auto problem = name_problem(info.name))
    throw RegistrationError("register_controller: controller '" + shown(info.name) + "': the name " + *problem);
  for (const std::string& gain : defaults.names())
    if (const auto problem = gain_name_problem(gain))
      throw RegistrationError("register_controller: controller '" + info.name + "': gain '" + shown(gain) + "': " + *problem);
  if (!factory) throw RegistrationError("register_controller: controller '" + info.name + "' has no factory");
  if (defaults.controller() != info.name)
    throw RegistrationError("register_controller: controller '" + info.name + "' given the gains of '" +
                            defaults.controller() + "'");
  defaults.validate();
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  if (r.entries.contains(info.name))
    throw RegistrationError("register_controller: controller '" + info.name + "' is already registered (" +
                            r.entries.at(info.name).info.summary + ")");
  std::string name = info.name;
  r.entries.emplace(std::move(name), Entry{std::move(info), std::move(defaults), std::move(factory)});
}

std::vector<std::string> controller_names() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [n, e] : r.entries) names.push_back(n);
  return names;
}

bool is_registered(std::string_view name) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  return r.entries.find(name) != r.entries.end();
}

const ControllerInfo& controller_info(std::string_view name) { return find(name).info; }

GainSet default_gains(std::string_view name) { return find(name).defaults; }

ControllerPair make_controller(std::string_view name, const GainSet& gains, const VehicleParams& nominal) {
  const Entry& entry = find(name);
  if (gains.controller() != entry.info.name)
    throw std::invalid_argument("controller '" + entry.info.name + "' given the gains of '" + gains.controller() + "'");
  gains.validate();
  ControllerPair pair = entry.factory(gains, nominal);
  if (!pair.position || !pair.attitude)
    throw std::logic_error("controller '" + entry.info.name + "': its factory returned no position or attitude loop");
  return pair;
}

std::optional<std::string> build_problem(std::string_view name, const GainSet& gains, const VehicleParams& nominal,
                                         ControllerPair* built) {
  try {
    ControllerPair pair = make_controller(name, gains, nominal);
    if (built != nullptr) *built = std::move(pair);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
  return std::nullopt;
}

}  // namespace quadfault::core
