#pragma once
/// \file The tokenizer of the Gmsh MSH 4.1 reader (mesh/gmsh_reader.cpp), not a public
/// interface: whitespace-separated tokens with 1-based line and column, and the number, count and
/// section-end readers whose failures name file:line:column, the key and the rule.
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "common/error.h"

namespace tmdfe::mesh::detail {

struct Token {
  std::string_view text;
  int line = 0;
  int column = 0;
};

/// Whitespace-separated tokens with 1-based line and column; a double-quoted string (a
/// $PhysicalNames name) is one token.
class Lexer {
 public:
  Lexer(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  SourceLocation where(const Token& t) const { return {file_, t.line, t.column}; }
  SourceLocation where_line(int line) const { return {file_, line, 1}; }

  [[noreturn]] void fail(const Token& t, const std::string& key, const std::string& what) const {
    throw InputError(where(t), key, what);
  }

  /// Position of the next token.
  SourceLocation here() {
    skip_space();
    return {file_, line_, column_};
  }

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }

  /// The next token; `what` names the expected item in the end-of-file message.
  Token next(const std::string& key, const std::string& what) {
    if (at_end()) {
      throw InputError(SourceLocation{file_, line_, column_}, key,
                       "unexpected end of file; expected " + what);
    }
    Token t{{}, line_, column_};
    const std::size_t start = pos_;
    if (text_[pos_] == '"') {
      const std::size_t close = text_.find_first_of("\"\n", pos_ + 1);
      if (close == std::string::npos || text_[close] != '"') {
        throw InputError(where(t), key, "unterminated quoted name; expected " + what);
      }
      advance(close + 1 - pos_);
    } else {
      std::size_t end = pos_;
      while (end < text_.size() && !std::isspace(static_cast<unsigned char>(text_[end]))) ++end;
      advance(end - pos_);
    }
    t.text = std::string_view(text_).substr(start, pos_ - start);
    return t;
  }

  /// True when nothing but blanks is left on the current line.
  bool line_is_done() const {
    std::size_t p = pos_;
    while (p < text_.size() && text_[p] != '\n') {
      if (!std::isspace(static_cast<unsigned char>(text_[p]))) return false;
      ++p;
    }
    return true;
  }

  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') advance(1);
  }

  long long integer(const std::string& key, const std::string& what) {
    const Token t = next(key, what);
    long long v = 0;
    const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc() || end != t.text.data() + t.text.size())
      bad_number(t, key, what, "an integer");
    return v;
  }

  /// An integer that must lie in [lo, hi] (counts, dimensions, flags).
  long long integer_in(const std::string& key, const std::string& what, long long lo,
                       long long hi) {
    const Token t = next(key, what);
    long long v = 0;
    const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc() || end != t.text.data() + t.text.size())
      bad_number(t, key, what, "an integer");
    if (v < lo || v > hi) {
      fail(t, key,
           std::string(t.text) + "; expected " + what + " in [" + std::to_string(lo) + ", " +
               std::to_string(hi) + "]");
    }
    return v;
  }

  double real(const std::string& key, const std::string& what) {
    const Token t = next(key, what);
    double v = 0;
    const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc() || end != t.text.data() + t.text.size() || !std::isfinite(v)) {
      bad_number(t, key, what, "a finite real number");
    }
    return v;
  }

  /// Consumes "$End<section>".
  void expect_end(const std::string& section) {
    const std::string key = "$" + section;
    const Token t = next(key, "$End" + section);
    if (t.text != "$End" + section) {
      fail(t, key,
           "found '" + std::string(t.text) + "'; expected $End" + section +
               " (the section holds more entries than its header declares, or is malformed)");
    }
  }

 private:
  [[noreturn]] void bad_number(const Token& t, const std::string& key, const std::string& what,
                               const char* kind) const {
    std::string msg = "'" + std::string(t.text) + "' is not " + kind + "; expected " + what;
    if (!t.text.empty() && t.text[0] == '$') {
      msg += " (the section holds fewer entries than its header declares)";
    }
    fail(t, key, msg);
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) advance(1);
  }

  void advance(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i, ++pos_) {
      if (text_[pos_] == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
    }
  }

  std::string text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace tmdfe::mesh::detail
