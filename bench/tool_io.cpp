#include "tool_io.hpp"

#include "exit_codes.hpp"
#include "output_paths.hpp"
#include "quadfault/reports/atomic_file.hpp"

#include <cmath>
#include <fstream>

namespace quadfault::bench {

namespace fs = std::filesystem;

double unit_ns(const std::string& unit) {
  if (unit == "ns") return 1.0;
  if (unit == "us") return 1e3;
  if (unit == "ms") return 1e6;
  if (unit == "s") return 1e9;
  throw BadInput("field 'time_unit' is not ns, us, ms or s: \"" + unit + "\"");
}

const nlohmann::json& field(const nlohmann::json& b, const char* key, bool (nlohmann::json::*is)() const noexcept,
                            const char* type) {
  const auto it = b.find(key);
  if (it == b.end()) throw BadInput(std::string("field '") + key + "' is missing");
  if (!((*it).*is)()) throw BadInput(std::string("field '") + key + "' is not " + type + ": " + it->dump());
  return *it;
}

double positive_time_ns(const nlohmann::json& b, const char* key) {
  const double time = field(b, key, &nlohmann::json::is_number, "a number").get<double>();
  if (!(std::isfinite(time) && time > 0.0))
    throw BadInput(std::string("field '") + key + "' is not a positive time: " + b[key].dump());
  const double ns = time * unit_ns(field_or<std::string>(b, "time_unit", &nlohmann::json::is_string, "a string", "ns"));
  if (!std::isfinite(ns)) throw BadInput(std::string("field '") + key + "' overflows in nanoseconds: " + b[key].dump());
  return ns;
}

nlohmann::json read_json_file(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::status(file, ec))) throw BadInput(file.string() + ": is not a regular file");
  std::ifstream in(file);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw BadInput(file.string() + ": not JSON: " + e.what());
  }
}

const nlohmann::json& benchmarks_of(const nlohmann::json& doc, const fs::path& file) {
  if (!doc.is_object() || !doc.contains("benchmarks") || !doc["benchmarks"].is_array())
    throw BadInput(file.string() + ": no \"benchmarks\" array (Google Benchmark's JSON output?)");
  return doc["benchmarks"];
}

void check_out_path(const std::string& option, const std::string& path, const std::vector<fs::path>& inputs) {
  try {
    cli::check_output_file(option, path, inputs);
  } catch (const cli::UsageError& e) {
    throw BadInput(e.what());
  }
}

void write_out(const std::string& path, std::string_view text) {
  try {
    reports::write_file_atomically(path, text);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot be written: " + e.what());
  }
}

std::string markdown_cell(std::string_view text) {
  std::string cell;
  for (const char c : text) cell += c == '|' ? std::string("\\|") : std::string(1, c);
  return cell;
}

}  // namespace quadfault::bench
