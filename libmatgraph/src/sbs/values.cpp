// Constant values of `.sbs` files and strict number parsing (no locale, no partial numbers).
#include "sbs/values.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>

namespace matgraph::sbs {

namespace {

struct TagInfo {
  const char* tag;
  ValueKind kind;
  int width;
};

constexpr TagInfo kTags[] = {
    {"constantValueFloat1", ValueKind::Float, 1},  {"constantValueFloat2", ValueKind::Float, 2},
    {"constantValueFloat3", ValueKind::Float, 3},  {"constantValueFloat4", ValueKind::Float, 4},
    {"constantValueInt32", ValueKind::Int, 1},     {"constantValueInt1", ValueKind::Int, 1},
    {"constantValueInt2", ValueKind::Int, 2},      {"constantValueInt3", ValueKind::Int, 3},
    {"constantValueInt4", ValueKind::Int, 4},      {"constantValueBool", ValueKind::Bool, 1},
    {"constantValueString", ValueKind::String, 0},
};

const TagInfo* find_tag(const char* tag) {
  for (const auto& t : kTags)
    if (std::strcmp(t.tag, tag) == 0) return &t;
  return nullptr;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Messages quote at most this much of a hostile attribute.
std::string clip(const std::string& s) { return s.size() > 40 ? s.substr(0, 40) + "..." : s; }

}  // namespace

std::string describe(const Value& v) {
  switch (v.kind) {
    case ValueKind::Float: return fmt::format("float{}", v.width());
    case ValueKind::Int: return fmt::format("int{}", v.width());
    case ValueKind::Bool: return "bool";
    case ValueKind::String: return "string";
  }
  return "?";
}

std::string show(const Value& v) {
  if (v.kind == ValueKind::String) return "'" + clip(v.s) + "'";
  if (v.v.size() == 1) return fmt::format("{:g}", v.v[0]);
  return fmt::format("[{:g}]", fmt::join(v.v, ", "));
}

bool is_constant_tag(const std::string& tag) { return find_tag(tag.c_str()) != nullptr; }

std::vector<double> parse_numbers(const std::string& text, const std::string& where) {
  std::vector<double> out;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    while (p < end && is_space(*p)) ++p;
    if (p == end) break;
    const char* tok = p;
    while (p < end && !is_space(*p)) ++p;
    const char* start = (*tok == '+') ? tok + 1 : tok;  // from_chars refuses a leading '+'
    double x = 0;
    auto [q, ec] = std::from_chars(start, p, x);
    if (ec != std::errc() || q != p || !std::isfinite(x) || start == p)
      throw FormatError(fmt::format("{}: '{}' is not a number", where, clip(std::string(tok, p))));
    out.push_back(x);
    if (out.size() > 64) throw FormatError(fmt::format("{}: more than 64 numbers", where));
  }
  return out;
}

std::int64_t parse_integer(const std::string& text, const std::string& where) {
  auto x = parse_numbers(text, where);
  if (x.size() != 1) throw FormatError(fmt::format("{}: expected one integer, got '{}'", where, clip(text)));
  if (x[0] != std::floor(x[0]) || std::fabs(x[0]) > 9.0e15)
    throw FormatError(fmt::format("{}: '{}' is not an integer", where, clip(text)));
  return static_cast<std::int64_t>(x[0]);
}

std::string parse_uid(const std::string& text, const std::string& where) {
  if (text.empty()) throw FormatError(fmt::format("{}: empty uid", where));
  if (text.size() > 20) throw FormatError(fmt::format("{}: uid '{}' is too long", where, clip(text)));
  for (char c : text)
    if (c < '0' || c > '9') throw FormatError(fmt::format("{}: uid '{}' is not a number", where, clip(text)));
  return text;
}

std::string child_v(const pugi::xml_node& n, const char* name) { return n.child(name).attribute("v").as_string(); }

Value parse_constant(const pugi::xml_node& el, const std::string& where) {
  const TagInfo* t = find_tag(el.name());
  if (!t)
    throw FormatError(fmt::format("{}: unexpected element <{}> (expected a constantValue*)", where, clip(el.name())));
  pugi::xml_attribute a = el.attribute("v");
  std::string what = fmt::format("{} <{}>", where, t->tag);
  if (!a) {
    if (t->kind == ValueKind::String) return Value::string("");
    throw FormatError(fmt::format("{}: no value (attribute v)", what));
  }
  std::string text = a.as_string();
  if (t->kind == ValueKind::String) return Value::string(text);
  if (t->kind == ValueKind::Bool) {
    std::string s = text;
    while (!s.empty() && is_space(s.back())) s.pop_back();
    while (!s.empty() && is_space(s.front())) s.erase(s.begin());
    if (s == "true") return Value::boolean(true);
    if (s == "false") return Value::boolean(false);
    auto x = parse_numbers(s, what);
    if (x.size() != 1 || (x[0] != 0.0 && x[0] != 1.0))
      throw FormatError(fmt::format("{}: '{}' is not a bool (0 or 1)", what, clip(text)));
    return Value::boolean(x[0] != 0.0);
  }
  auto x = parse_numbers(text, what);
  if (static_cast<int>(x.size()) != t->width)
    throw FormatError(fmt::format("{}: expected {} number{}, got {} ('{}')", what, t->width, t->width == 1 ? "" : "s",
                                  x.size(), clip(text)));
  if (t->kind == ValueKind::Int)
    for (double e : x)
      if (e != std::floor(e) || std::fabs(e) > 9.0e15)
        throw FormatError(fmt::format("{}: '{}' is not an integer", what, clip(text)));
  return {t->kind, std::move(x), {}};
}

bool parse_constant_child(const pugi::xml_node& parent, const std::string& where, Value& out) {
  for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (!is_constant_tag(c.name())) continue;
    out = parse_constant(c, where);
    return true;
  }
  return false;
}

}  // namespace matgraph::sbs
