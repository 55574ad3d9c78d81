#include "quadfault/faults/catalog.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "quadfault/faults/scenario_parser.hpp"

namespace quadfault::faults {

std::vector<std::filesystem::path> list_catalog(const std::filesystem::path& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec))
    throw ScenarioError(directory.string(), std::nullopt, "", "", std::filesystem::exists(directory, ec)
                                                                       ? "the catalog is not a directory"
                                                                       : "catalog directory does not exist");
  std::vector<std::filesystem::path> files;
  std::filesystem::directory_iterator it(directory, ec);
  for (; !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    const std::filesystem::path& file = it->path();
    if (file.filename().string().starts_with(".")) continue;  // hidden, as the shell's *.yaml leaves it
    if (file.extension() != ".yaml") continue;
    // A *.yaml entry that is not a readable regular file (a symlink loop, a dangling link, a
    // directory) is a bad catalog, named, not skipped.
    std::error_code entry_ec;
    if (!it->is_regular_file(entry_ec))
      throw ScenarioError(it->path().string(), std::nullopt, "", "",
                          entry_ec ? fmt::format("cannot read the catalog entry: {}", entry_ec.message())
                                   : "catalog entry is not a regular file");
    files.push_back(it->path());
  }
  if (ec) throw ScenarioError(directory.string(), std::nullopt, "", "", fmt::format("cannot list the catalog: {}", ec.message()));
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return a.filename() < b.filename(); });
  return files;
}

std::vector<Scenario> load_catalog(const std::filesystem::path& directory) {
  std::vector<Scenario> scenarios;
  std::map<std::string, std::string> file_by_name;
  for (const auto& file : list_catalog(directory)) {
    Scenario s = parse_scenario_file(file);
    const auto [it, inserted] = file_by_name.emplace(s.name, file.string());
    if (!inserted)
      throw ScenarioError(file.string(), std::nullopt, "name", s.name, fmt::format("same name as {}", it->second));
    scenarios.push_back(std::move(s));
  }
  return scenarios;
}

}  // namespace quadfault::faults
