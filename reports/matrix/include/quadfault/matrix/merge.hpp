#pragma once
// Merging the outputs of sharded runs (--shard K/N) into one output folder.
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "quadfault/matrix/cells.hpp"

namespace quadfault::matrix {

/// The shard folders do not make up this matrix (bad input, exit 2); file system failures while
/// copying stay std::runtime_error (internal, exit 3).
class MergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Checks that the shard folders' manifests (shard-K-of-N.json) are of this matrix (same digest),
/// agree on N, include every K in 1..N once, and list every cell exactly once with its file present;
/// then copies every cell's files into out_dir/cells. Throws MergeError naming the missing shard or
/// cell, the duplicated cell and the folders that both hold it, or the stale or malformed manifest,
/// before anything is written.
/// The checks of merge_shards alone (nothing is written): the cell files to copy, in order.
[[nodiscard]] std::vector<std::filesystem::path> check_shards(const MatrixSpec& spec, const std::vector<Cell>& cells,
                                                              const std::vector<std::filesystem::path>& shard_dirs);
void merge_shards(const MatrixSpec& spec, const std::vector<Cell>& cells,
                  const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out_dir);

}  // namespace quadfault::matrix
