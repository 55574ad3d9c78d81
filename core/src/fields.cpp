#include "quadfault/core/fields.hpp"

#include <array>
#include <charconv>

namespace quadfault::core {

std::string number_text(double value) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return ec == std::errc{} ? std::string(buf.data(), end) : std::string("?");
}

std::string Range::rule() const {
  const bool low = lo > -kInf, high = hi < kInf;
  if (low && high)
    return "must be in " + std::string(lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
           (hi_open ? ")" : "]");
  if (low) return std::string(lo_open ? "must be > " : "must be >= ") + number_text(lo);
  if (high) return std::string(hi_open ? "must be < " : "must be <= ") + number_text(hi);
  return "";
}

}  // namespace quadfault::core
