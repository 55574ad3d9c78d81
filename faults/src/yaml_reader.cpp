#include "quadfault/faults/detail/yaml_reader.hpp"

#include <algorithm>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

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

namespace {

/// Where each document of a YAML stream starts (its first token: '---' when it has one) and where
/// its root node starts (the mark YAML::Load gives it).
class DocumentRoots : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts, roots;
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    in_root_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { root(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { root(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override { root(mark); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    root(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    root(mark);
  }
  void OnMapEnd() override {}

 private:
  void root(const YAML::Mark& mark) {
    if (in_root_) roots.push_back(mark);
    in_root_ = false;
  }
  bool in_root_ = false;
};

}  // namespace

YAML::Node load_document(const Context& ctx, const std::string& text) {
  try {
    // Not YAML::LoadAll: on some inputs (a ',' at the top level) yaml-cpp 0.7's parser yields empty
    // documents forever without reading on. Two documents at most are read: a second one is an
    // error, and one whose root is where the first's is means the parser is stuck there. yaml-cpp
    // also starts a document at what follows a complete flow root ('{a: 1},' or '[1]\n{b: 2}'):
    // a second document only when it starts with '---'.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentRoots documents;
    while (documents.roots.size() < 2 && parser.HandleNextDocument(documents)) {
    }
    if (documents.roots.size() == 2) {
      if (documents.roots[1].pos == documents.roots[0].pos)
        ctx.fail(documents.roots[1], "", "", "YAML: cannot parse from here (a ',' outside [...] or {...}?)");
      const auto start = static_cast<std::size_t>(std::max(documents.starts[1].pos, 0));
      if (start < text.size() && text.compare(start, 3, "---") == 0)
        ctx.fail(documents.roots[1], "", "", "a second YAML document ('---'): a file holds one document");
      ctx.fail(documents.starts[1], "", "", "YAML: content after the end of the document (a ',' outside [...] or {...}?)");
    }
    return YAML::Load(text);  // the one document
  } catch (const YAML::Exception& e) {
    throw ScenarioError(ctx.file(), position_of(e.mark), "", "", fmt::format("YAML: {}", e.msg));
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace quadfault::faults::yaml
