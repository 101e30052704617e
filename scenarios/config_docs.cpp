#include "scenarios/config_docs.h"

#include <stdexcept>

namespace regolith::scenarios {
namespace {

std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string MarkdownTable(const std::vector<FieldDoc>& rows) {
  std::string out = "| key | unit | bounds | default | description |\n|---|---|---|---|---|\n";
  for (const FieldDoc& r : rows) {
    out += "| `" + Cell(r.key) + "` | " + Cell(r.unit) + " | " + Cell(r.bounds) + " | " + Cell(r.value) + " | " +
           Cell(r.doc) + " |\n";
  }
  return out;
}

namespace {

/// [start of the section, start of the end marker) in `text`.
std::pair<size_t, size_t> SectionRange(const std::string& text, const std::string& begin, const std::string& end) {
  const size_t b = text.find(begin);
  const size_t e = b == std::string::npos ? b : text.find(end, b);
  if (e == std::string::npos) throw std::runtime_error("no section between '" + begin + "' and '" + end + "'");
  const size_t start = text.find('\n', b);
  return {start == std::string::npos || start > e ? e : start + 1, e};
}

}  // namespace

std::string GeneratedSection(const std::string& text, const std::string& begin, const std::string& end) {
  const auto [start, stop] = SectionRange(text, begin, end);
  return text.substr(start, stop - start);
}

std::string ReplaceGeneratedSection(const std::string& text, const std::string& begin, const std::string& end,
                                    const std::string& content) {
  const auto [start, stop] = SectionRange(text, begin, end);
  return text.substr(0, start) + content + text.substr(stop);
}

}  // namespace regolith::scenarios
