#pragma once
// Writing output files so that a reader (or a resumed run) never sees half a file.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace quadfault::reports {

/// Writes `contents` to `path` atomically: creates the parent directories, writes a temporary file
/// beside it (unique per process and call, so threads may write different files concurrently),
/// flushes it to disk (fsync) and renames it over `path`. On failure removes the temporary file and
/// throws std::runtime_error naming the path and the system error.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

/// The whole file as bytes, or nothing when it cannot be opened (the caller says what that means).
[[nodiscard]] std::optional<std::string> read_file(const std::filesystem::path& path);

/// A temporary name beside `path` for the same purpose ("<path>.tmp-<pid>-<n>"), for outputs that
/// another program writes (gnuplot) before the caller renames them with commit_file.
[[nodiscard]] std::filesystem::path temporary_path_for(const std::filesystem::path& path);

/// Why write_file_atomically(path, ...) could not create its file, found before anything is written:
/// a folder stands at `path`, or another user's file that a sticky folder keeps this process from
/// replacing; the nearest existing folder on the way to `path` is not a folder, or this process
/// cannot create a file in it (tried with a temporary file, removed at once). nullopt when it can.
[[nodiscard]] std::optional<std::string> why_unwritable(const std::filesystem::path& path);
/// why_unwritable of dir / name for each name in turn: the first reason, or nullopt when every one
/// can be written (a writer's fixed names, checked before anything is flown).
[[nodiscard]] std::optional<std::string> why_any_unwritable(const std::filesystem::path& dir,
                                                            std::initializer_list<std::string_view> names);
[[nodiscard]] std::optional<std::string> why_any_unwritable(const std::filesystem::path& dir,
                                                            std::span<const std::string_view> names);
/// Why a file could not be written into the folder `dir` (created if missing): a file stands
/// there, or why_unwritable of a file in it. nullopt when one can.
[[nodiscard]] std::optional<std::string> why_folder_unusable(const std::filesystem::path& dir);

/// NAME_MAX of Linux file systems: the longest file name, in bytes.
inline constexpr std::size_t kMaxFileNameBytes = 255;
/// The longest suffix temporary_path_for adds (the largest pid and counter).
inline constexpr std::string_view kLongestTemporarySuffix = ".tmp-4294967295-18446744073709551615";

/// Renames `temporary` over `path` (atomic on one file system); throws std::runtime_error naming
/// both on failure.
void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& path);

}  // namespace quadfault::reports
