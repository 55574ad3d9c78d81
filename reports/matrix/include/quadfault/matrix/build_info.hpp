#pragma once
// What this build is: the project version and the digest of the library sources it was built from
// (cmake/SourceDigest.cmake). Both enter a matrix's resume digest; `quadfault --version` prints them.
#include <string_view>

namespace quadfault::matrix {

[[nodiscard]] std::string_view version() noexcept;
/// SHA-256 (hex) over every C++ source and header of the library folders.
[[nodiscard]] std::string_view source_digest() noexcept;

}  // namespace quadfault::matrix
