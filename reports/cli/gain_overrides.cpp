#include "gain_overrides.hpp"

#include "exit_codes.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

namespace quadfault::cli {

core::GainSet gains_with_overrides(const std::string& controller, const std::vector<std::string>& overrides) {
  core::GainSet gains = core::default_gains(controller);
  std::map<std::string, std::string> given;  // key -> "key=value" as typed
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw UsageError("--gain '" + item + "': expected KEY=VALUE");
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    // A second value for one gain is a slip (the last one silently won), as a duplicate key in a file.
    if (const auto it = given.find(key); it != given.end())
      throw UsageError("--gain " + item + ": " + key + " is already given (--gain " + it->second + ")");
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
      throw UsageError("--gain " + key + ": value '" + text + "' is not a finite number");
    try {
      gains.set(key, value);
    } catch (const std::invalid_argument& e) {  // core::UnknownGain, or a value set() refuses
      throw UsageError("--gain " + item + ": " + e.what());
    }
    given[key] = item;
  }
  // Validated once every key is set: a rule across two gains does not depend on the order given.
  try {
    gains.validate();
  } catch (const std::invalid_argument& e) {
    // The override of the field the rule names, else all of them (a plugin's gains may throw a
    // plain invalid_argument, without a field).
    const auto* invalid = dynamic_cast<const core::InvalidParameter*>(&e);
    const auto it = invalid ? given.find(invalid->field()) : given.end();
    std::string named;
    if (it != given.end()) named = it->second;
    else
      for (const std::string& item : overrides) named += (named.empty() ? "" : " ") + item;
    throw UsageError(named.empty() ? std::string(e.what()) : "--gain " + named + ": " + e.what());
  }
  return gains;
}

}  // namespace quadfault::cli
