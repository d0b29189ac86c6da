// Text prompts to words: UTF-8 checked, lowercased, split at everything but letters and digits.
#include <fmt/format.h>

#include "matgraph/encode.hpp"

namespace matgraph {
namespace {

// Length of the UTF-8 sequence starting at s[i] (0: malformed), checking continuation bytes,
// overlong forms, surrogates and the upper bound.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if ((c & 0xE0) == 0xC0) n = 2, cp = c & 0x1F;
  else if ((c & 0xF0) == 0xE0) n = 3, cp = c & 0x0F;
  else if ((c & 0xF8) == 0xF0) n = 4, cp = c & 0x07;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3F);
  }
  if ((n == 2 && cp < 0x80) || (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000)) return 0;  // overlong
  if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

// Unicode punctuation and spaces most often met in prompts, treated as separators.
bool is_separator_sequence(const std::string& seq) {
  static const char* const seps[] = {"\u00A0", "\u2013", "\u2014", "\u2018", "\u2019", "\u201C",
                                     "\u201D", "\u2026", "\u00B7", "\u2022", "\u3000", "\uFEFF"};
  for (const char* sp : seps)
    if (seq == sp) return true;
  return false;
}

}  // namespace

std::vector<std::string> prompt_words(const std::string& text) {
  const std::size_t n = std::min(text.size(), kMaxPromptBytes);
  std::vector<std::string> words;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty() && words.size() < kMaxPromptWords) words.push_back(cur);
    cur.clear();
  };
  for (std::size_t i = 0; i < n;) {
    const std::size_t len = utf8_length(text, i);
    if (len == 0) {
      if (i + 4 > n && n < text.size()) break;  // a sequence cut by the byte limit: stop before it
      throw EvalError(
          fmt::format("text prompt: byte {} is not valid UTF-8 (0x{:02x})", i, static_cast<unsigned char>(text[i])));
    }
    if (i + len > n) break;
    if (len == 1) {
      const char c = text[i];
      if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) cur += c;
      else if (c >= 'A' && c <= 'Z') cur += static_cast<char>(c - 'A' + 'a');
      else if (c == '\0') throw EvalError(fmt::format("text prompt: a NUL byte at {}", i));
      else flush();
    } else {
      const std::string seq = text.substr(i, len);
      if (is_separator_sequence(seq)) flush();
      else cur += seq;
    }
    i += len;
    if (words.size() >= kMaxPromptWords) break;
  }
  flush();
  if (words.empty())
    throw EvalError(text.find_first_not_of(" \t\r\n") == std::string::npos
                        ? "text prompt: the prompt is empty"
                        : "text prompt: no word in it (only punctuation or symbols); describe the material in words");
  return words;
}

}  // namespace matgraph
