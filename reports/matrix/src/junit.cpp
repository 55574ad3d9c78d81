#include "quadfault/matrix/detail/junit.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "quadfault/core/detail/shown_text.hpp"

namespace quadfault::matrix {

namespace {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      // XML 1.0 has no other control character, not even as a reference: shown as \xNN.
      case '\t': case '\n': case '\r': out += c; break;
      default: out += core::is_control_character(c) ? core::escaped(std::string_view(&c, 1)) : std::string(1, c);
    }
  }
  return out;
}

}  // namespace

std::string junit_xml(const std::string& matrix_name, const std::vector<GateResult>& gates,
                      const std::vector<CellResult>& results) {
  const auto gate_failures = std::count_if(gates.begin(), gates.end(), [](const auto& g) { return !g.holds; });
  const auto cell_failures =
      std::count_if(results.begin(), results.end(), [](const auto& r) { return r.outcome != "completed"; });
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += fmt::format("<testsuites name=\"quadfault matrix {}\" tests=\"{}\" failures=\"{}\">\n", xml_escape(matrix_name),
                     gates.size() + results.size(), gate_failures + cell_failures);
  xml += fmt::format("  <testsuite name=\"gates\" tests=\"{}\" failures=\"{}\">\n", gates.size(), gate_failures);
  for (const GateResult& g : gates) {
    xml += fmt::format("    <testcase classname=\"gates\" name=\"{}\"", xml_escape(g.name));
    if (g.holds) {
      xml += "/>\n";
      continue;
    }
    std::string details;
    for (const auto& f : g.failures) details += f + "\n";
    xml += fmt::format(">\n      <failure message=\"{}\">{}</failure>\n    </testcase>\n",
                       xml_escape(g.description), xml_escape(details));
  }
  xml += "  </testsuite>\n";
  xml += fmt::format("  <testsuite name=\"cells\" tests=\"{}\" failures=\"{}\">\n", results.size(), cell_failures);
  for (const CellResult& r : results) {
    xml += fmt::format("    <testcase classname=\"cells.{}\" name=\"{}\"", xml_escape(r.scenario), xml_escape(r.id));
    if (r.outcome == "completed") {
      xml += "/>\n";
      continue;
    }
    xml += fmt::format(">\n      <failure message=\"{}\">{}</failure>\n    </testcase>\n", xml_escape(r.outcome),
                       xml_escape(r.message));
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

}  // namespace quadfault::matrix
