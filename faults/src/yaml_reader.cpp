#include "quadfault/faults/yaml_reader.hpp"

namespace quadfault::faults::yaml {

std::optional<SourcePosition> position_of(const YAML::Mark& mark) {
  if (mark.is_null()) return std::nullopt;
  return SourcePosition{mark.line + 1, mark.column + 1};
}

std::string value_text(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "";
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::string kind_of(const YAML::Node& node) {
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a mapping";
  if (node.IsScalar()) return "a scalar";
  return "nothing";
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace quadfault::faults::yaml
