#include "gain_overrides.hpp"

#include "exit_codes.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace quadfault::cli {

core::GainSet gains_with_overrides(const std::string& controller, const std::vector<std::string>& overrides) {
  core::GainSet gains = core::default_gains(controller);
  for (const std::string& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw UsageError("--gain '" + item + "': expected KEY=VALUE");
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
      throw UsageError("--gain " + key + ": value '" + text + "' is not a finite number");
    try {
      gains.set(key, value);
      gains.validate();
    } catch (const std::invalid_argument& e) {
      throw UsageError("--gain " + item + ": " + e.what());
    }
  }
  return gains;
}

}  // namespace quadfault::cli
