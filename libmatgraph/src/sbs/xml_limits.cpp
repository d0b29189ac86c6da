// Limits for untrusted `.sbs` XML. pugixml parses without recursion, but a hostile file could still be
// huge or nested millions of levels deep; both are refused before the tree is built.
#include "sbs/xml_limits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>

#include "sbs/values.hpp"

namespace matgraph::sbs {

namespace {

// The offset of the '>' that ends a tag whose text starts at `from`, skipping quoted attribute
// values (and, with `subset`, a DOCTYPE's bracketed internal subset); s.size() when there is none.
std::size_t tag_end(std::string_view s, std::size_t from, bool subset) {
  int brackets = 0;
  char quote = 0;
  std::size_t e = from;
  for (; e < s.size(); ++e) {
    const char d = s[e];
    if (quote) {
      if (d == quote) quote = 0;
    } else if (d == '"' || d == '\'') quote = d;
    else if (subset && d == '[') ++brackets;
    else if (subset && d == ']') --brackets;
    else if (d == '>' && brackets <= 0) break;
  }
  return e;
}

// The element nesting depth of raw XML text, without building anything. Comments, CDATA,
// processing instructions and the DOCTYPE are skipped; quotes inside tags are respected. Stops at
// the first element deeper than max_depth and returns its offset; text that is not well formed is
// left for pugixml to report.
std::size_t scan_depth(std::string_view s, int max_depth) {
  const std::size_t n = s.size(), npos = std::string_view::npos;
  int depth = 0;
  std::size_t i = 0;
  auto starts = [&](std::size_t at, std::string_view w) { return s.compare(at, w.size(), w) == 0; };
  while (i < n) {
    std::size_t lt = s.find('<', i);
    if (lt == npos || lt + 1 >= n) return npos;
    char c = s[lt + 1];
    std::size_t e;
    if (starts(lt, "<!--")) {
      e = s.find("-->", lt + 4);
      if (e == npos) return npos;
      i = e + 3;
    } else if (starts(lt, "<![CDATA[")) {
      e = s.find("]]>", lt + 9);
      if (e == npos) return npos;
      i = e + 3;
    } else if (c == '?') {
      e = s.find("?>", lt + 2);
      if (e == npos) return npos;
      i = e + 2;
    } else if (c == '!') {  // DOCTYPE, possibly with an internal subset in brackets
      e = tag_end(s, lt + 2, true);
      if (e >= n) return npos;
      i = e + 1;
    } else if (c == '/') {
      depth = std::max(0, depth - 1);
      e = s.find('>', lt + 2);
      if (e == npos) return npos;
      i = e + 1;
    } else {
      e = tag_end(s, lt + 1, false);
      if (e >= n) return npos;
      if (s[e - 1] != '/' && ++depth > max_depth) return lt;
      i = e + 1;
    }
  }
  return npos;
}

std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

}  // namespace

int tree_depth(const pugi::xml_node& root) {
  int depth = 1, deepest = 0;
  pugi::xml_node n = root.first_child();
  while (n) {
    if (n.type() == pugi::node_element) deepest = std::max(deepest, depth);
    if (n.first_child()) {
      n = n.first_child();
      ++depth;
      continue;
    }
    while (!n.next_sibling()) {
      n = n.parent();
      --depth;
      if (!n || n == root) return deepest;
    }
    n = n.next_sibling();
  }
  return deepest;
}

void parse_xml_limited(const std::string& text, std::size_t max_bytes, int max_depth, pugi::xml_document& doc) {
  if (text.size() > max_bytes)
    throw FormatError(fmt::format("the file is {} bytes, more than the limit of {} bytes", text.size(), max_bytes));
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw FormatError("not XML: the file is empty");
  std::size_t deep = scan_depth(text, max_depth);
  if (deep != std::string_view::npos) {
    auto [line, col] = line_column(text, deep);
    throw FormatError(
        fmt::format("XML nested deeper than {} levels (at offset {}, line {}, column {})", max_depth, deep, line, col));
  }
  pugi::xml_parse_result r = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
  if (!r) {
    auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, r.offset));
    auto [line, col] = line_column(text, offset);
    std::string what;
    switch (r.status) {
      case pugi::status_no_document_element: what = "not XML (no element found)"; break;
      case pugi::status_end_element_mismatch:
        // An element left open at the end of the text: the usual sign of a cut-off file.
        what = offset + 16 >= text.size() ? "truncated XML (elements left open at the end)" : "malformed XML";
        break;
      default:
        what = offset + 16 >= text.size() ? "truncated XML" : "malformed XML";
        if (text.find('<') == std::string::npos) what = "not XML";
        break;
    }
    throw FormatError(
        fmt::format("{}: {} at offset {} (line {}, column {})", what, r.description(), offset, line, col));
  }
  pugi::xml_node first = doc.document_element();
  if (!first) throw FormatError("not XML (no element found)");
  int d = tree_depth(doc);
  if (d > max_depth) throw FormatError(fmt::format("XML nested deeper than {} levels ({})", max_depth, d));
}

}  // namespace matgraph::sbs
