#include "quadfault/matrix/build_info.hpp"

#include "quadfault/matrix/source_digest.hpp"

namespace quadfault::matrix {

std::string_view version() noexcept { return QUADFAULT_VERSION; }
std::string_view source_digest() noexcept { return QUADFAULT_SOURCE_DIGEST; }

}  // namespace quadfault::matrix
