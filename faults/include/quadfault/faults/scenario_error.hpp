#pragma once
// The one error a bad scenario raises: what() is "file:line:column: key 'K': value 'V': reason"
// (line and column 1-based; "file: key ..." when there is no position, e.g. a sweep's set_parameter;
// "file: reason" for an error of the whole file, which has no key: it cannot be read, its YAML is broken).
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <cstddef>

#include "quadfault/core/detail/shown_text.hpp"

namespace quadfault::faults {

struct SourcePosition {
  int line = 0;     ///< 1-based
  int column = 0;   ///< 1-based
};

// The echo rule of every reader (core/detail/shown_text.hpp), under the names the scenario readers use.
using core::kMaxShownBytes;
using core::shown;

/// The message echoes file, key and value through shown(); the accessors return them whole.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, std::optional<SourcePosition> position, std::string key,
                std::string value, std::string reason);
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  [[nodiscard]] const std::optional<SourcePosition>& position() const noexcept { return position_; }
  [[nodiscard]] const std::string& key() const noexcept { return key_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }

 private:
  std::string file_;
  std::optional<SourcePosition> position_;
  std::string key_, value_, reason_;
};

}  // namespace quadfault::faults
