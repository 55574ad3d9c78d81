#include "quadfault/matrix/merge.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "quadfault/core/detail/shown_text.hpp"
#include "quadfault/matrix/runner.hpp"
#include "quadfault/reports/atomic_file.hpp"

namespace quadfault::matrix {

namespace fs = std::filesystem;

namespace {

/// A manifest the runner wrote: a regular file (a FIFO would block the read, a folder fail it as exit
/// 3) of at most kMaxManifestBytes (the ids of the largest matrix, kMaxCells ids of at most 255
/// bytes each, quoted and indented, take about 27 MB).
std::string read_shard_file(const fs::path& path) {
  constexpr std::uintmax_t kMaxManifestBytes = 64u << 20;
  std::error_code ec;
  if (!fs::is_regular_file(fs::status(path, ec))) throw MergeError(path.string() + ": is not a regular file");
  if (const std::uintmax_t bytes = fs::file_size(path, ec); !ec && bytes > kMaxManifestBytes)
    throw MergeError(fmt::format("{}: {} bytes, more than a manifest of the largest matrix (at most {})", path.string(),
                                 bytes, kMaxManifestBytes));
  auto text = reports::read_file(path);
  if (!text) throw MergeError("cannot read " + path.string());
  return std::move(*text);
}

struct Manifest {
  fs::path dir;
  Shard shard;
  std::vector<std::string> cells;
};

/// The one manifest in a shard folder.
Manifest read_manifest(const MatrixSpec& spec, const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::is_directory(status))
    throw MergeError(fmt::format("{}: {}, expected a shard's output folder", dir.string(),
                                 fs::exists(status) ? "is not a folder" : "does not exist"));
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename().string().starts_with("shard-") && entry.path().extension() == ".json")
      found.push_back(entry.path());
  if (ec) throw MergeError(fmt::format("{}: cannot list it: {}", dir.string(), ec.message()));
  if (found.size() != 1)
    throw MergeError(fmt::format("{}: expected one shard-K-of-N.json, found {}", dir.string(), found.size()));
  const auto doc = nlohmann::json::parse(read_shard_file(found[0]), nullptr, false);
  const auto is_text_list = [](const nlohmann::json& list) {
    return list.is_array() && std::all_of(list.begin(), list.end(), [](const auto& x) { return x.is_string(); });
  };
  const auto is_text = [&doc](const char* key) { return doc.contains(key) && doc[key].is_string(); };
  if (doc.is_discarded() || !doc.is_object() || !is_text("matrix") || !is_text("plant") || !is_text("digest") ||
      !is_text("shard") || !doc.contains("cells") || !is_text_list(doc["cells"]))
    throw MergeError(found[0].string() +
                     ": not a shard manifest of this version of quadfault (needs strings matrix, plant, digest and shard, a list of "
                     "cell ids)");
  // The name and the plant are in the digest too; checked first, they say what differs.
  if (const std::string matrix = doc["matrix"].get<std::string>(); matrix != spec.name)
    throw MergeError(fmt::format("{}: key 'matrix': value '{}': written for another matrix (this one is '{}')",
                                 found[0].string(), core::shown(matrix), spec.name));
  if (const std::string plant = doc["plant"].get<std::string>(); plant != plant::to_string(spec.plant))
    throw MergeError(fmt::format("{}: key 'plant': value '{}': flown on another plant than this merge's {} (merge with "
                                 "the shards' --plant)",
                                 found[0].string(), core::shown(plant), plant::to_string(spec.plant)));
  if (doc["digest"].get<std::string>() != spec.digest)
    throw MergeError(found[0].string() + ": written for another version of the matrix (digest differs)");
  Shard shard;
  try {
    shard = parse_shard(doc["shard"].get<std::string>(), "key 'shard': value");
  } catch (const std::invalid_argument& e) {
    throw MergeError(found[0].string() + ": " + e.what());
  }
  // The runner names the file by the shard it records: a renamed or copied manifest says another.
  if (found[0].filename() != shard_manifest_name(shard))
    throw MergeError(fmt::format("{}: key 'shard': value '{}': the file's name is that of another shard",
                                 found[0].string(), doc["shard"].get<std::string>()));
  return Manifest{dir, shard, doc["cells"].get<std::vector<std::string>>()};
}

}  // namespace

std::vector<fs::path> check_shards(const MatrixSpec& spec, const std::vector<Cell>& cells,
                                   const std::vector<fs::path>& shard_dirs) {
  std::vector<Manifest> manifests;
  for (const auto& dir : shard_dirs) manifests.push_back(read_manifest(spec, dir));
  if (manifests.empty()) throw MergeError("merge: no shard folders given");
  const int count = manifests.front().shard.count;
  std::map<int, fs::path> shards;
  for (const Manifest& m : manifests) {
    if (m.shard.count != count)
      throw MergeError(fmt::format("{} is shard {}/{}, but {} is of {} shards", m.dir.string(), m.shard.index,
                                           m.shard.count, manifests.front().dir.string(), count));
    if (const auto [it, fresh] = shards.emplace(m.shard.index, m.dir); !fresh)
      throw MergeError(fmt::format("shard {}/{} given twice: {} and {}", m.shard.index, count,
                                           it->second.string(), m.dir.string()));
  }
  for (int k = 1; k <= count; ++k)
    if (!shards.count(k)) throw MergeError(fmt::format("shard {}/{} is missing", k, count));

  std::map<std::string, fs::path> holder;
  for (const Manifest& m : manifests)
    for (const auto& id : m.cells)
      if (const auto [it, fresh] = holder.emplace(id, m.dir); !fresh)
        throw MergeError(it->second == m.dir
                             ? fmt::format("cell {} is listed twice in the manifest of {}", id, m.dir.string())
                             : fmt::format("cell {} is in two shards: {} and {}", id, it->second.string(), m.dir.string()));
  // Every check before the first copy: a failed merge writes nothing.
  std::set<std::string> expected;
  std::vector<fs::path> copies;
  for (const Cell& c : cells) {
    expected.insert(c.id);
    const auto it = holder.find(c.id);
    if (it == holder.end()) throw MergeError("cell " + c.id + " is in no shard");
    std::vector<fs::path> files = {cell_json_path(it->second, c.id)};
    if (spec.store_traces) files.insert(files.begin(), cell_trace_path(it->second, c.id));
    for (const fs::path& file : files) {
      if (!fs::exists(file)) throw MergeError("cell " + c.id + ": " + file.string() + " is missing (unfinished shard?)");
      copies.push_back(file);
    }
    std::optional<CellResult> finished;
    try {
      finished = read_finished_cell(spec, it->second, c);  // the cell file and its trace read
    } catch (const CorruptCellFile& e) {
      throw MergeError(e.what());
    }
    if (!finished)
      throw MergeError("cell " + c.id + ": " + cell_json_path(it->second, c.id).string() +
                       " is not a cell of this version of the matrix (unreadable, or its digest differs)");
  }
  for (const auto& [id, dir] : holder)
    if (!expected.count(id)) throw MergeError("cell " + id + " in " + dir.string() + " is not in this matrix");
  return copies;
}

void merge_shards(const MatrixSpec& spec, const std::vector<Cell>& cells, const std::vector<fs::path>& shard_dirs,
                  const fs::path& out_dir) {
  const std::vector<fs::path> files = check_shards(spec, cells, shard_dirs);
  create_cells_dir(out_dir);
  for (const fs::path& from : files)
    reports::write_file_atomically(cells_dir(out_dir) / from.filename(), read_shard_file(from));
}

}  // namespace quadfault::matrix
