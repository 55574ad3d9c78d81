#pragma once
// The message of the one exception type a test means: what() of an Error that f throws, or
// "no exception" when f returns. Another exception type escapes and fails the test, so a check on
// the message cannot pass on a different error.
#include <string>
#include <utility>

namespace quadfault::testing {

template <class Error, class F>
[[nodiscard]] std::string thrown_message(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const Error& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace quadfault::testing
