#pragma once
// SHA-256 (FIPS 180-4) of a file's bytes: the plugin files' digests in a matrix's resume digest.
// Internal (detail/): the plugin loader's digests.
#include <filesystem>
#include <string>
#include <string_view>

namespace quadfault::matrix {

/// Lower-case hex SHA-256 of the bytes.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);
/// Lower-case hex SHA-256 of the file's contents; throws std::runtime_error naming an unreadable file.
[[nodiscard]] std::string sha256_file_hex(const std::filesystem::path& file);

}  // namespace quadfault::matrix
