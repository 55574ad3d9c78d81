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

bool is_utf8(std::string_view text) noexcept {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto b = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (b < 0x80) { ++i; continue; }
    if ((b & 0xE0u) == 0xC0u) { n = 1; cp = b & 0x1Fu; }
    else if ((b & 0xF0u) == 0xE0u) { n = 2; cp = b & 0x0Fu; }
    else if ((b & 0xF8u) == 0xF0u) { n = 3; cp = b & 0x07u; }
    else return false;
    if (n >= text.size() - i) return false;  // the sequence runs past the end
    for (std::size_t k = 1; k <= n; ++k) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      if ((c & 0xC0u) != 0x80u) return false;
      cp = (cp << 6) | (c & 0x3Fu);
    }
    // Overlong forms, surrogates and values past U+10FFFF are not UTF-8 (RFC 3629).
    static constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}

YAML::Node load_document(const Context& ctx, const std::string& text) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(ctx.file(), position_of(e.mark), "", "", fmt::format("YAML: {}", e.msg));
  }
  if (documents.size() > 1)
    ctx.fail(documents[1].Mark(), "", "", "a second YAML document ('---'): a file holds one document");
  return documents.empty() ? YAML::Node() : documents.front();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace quadfault::faults::yaml
