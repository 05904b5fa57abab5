#include "planner/symbolic/pddl_lexer.h"

#include <cctype>

namespace attache::symbolic {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool is_delimiter(char c) {
  return is_space(c) || c == '(' || c == ')' || c == '[' || c == ']' || c == ';';
}

constexpr std::size_t kDescribeLimit = 60;

/// Real PDDL nests a few dozen levels; the parser and ~SExpr recurse, so refuse absurd depths
/// with an error instead of overflowing the stack.
constexpr std::size_t kMaxNesting = 1000;

void describe_into(const SExpr& e, std::string& out) {
  if (out.size() > kDescribeLimit) return;
  switch (e.kind) {
    case SExpr::Kind::Symbol:
      out += e.text;
      return;
    case SExpr::Kind::List:
    case SExpr::Kind::Bracket: {
      out += e.is_list() ? '(' : '[';
      for (std::size_t i = 0; i < e.children.size(); ++i) {
        if (i > 0) out += ' ';
        describe_into(e.children[i], out);
        if (out.size() > kDescribeLimit) {
          out += " ...";
          break;
        }
      }
      out += e.is_list() ? ')' : ']';
      return;
    }
  }
}

}  // namespace

std::string to_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Lexer::Lexer(const std::string& text, std::string file) : text_(text), file_(std::move(file)) {}

SourceLocation Lexer::here() const {
  return SourceLocation{file_, line_, column_};
}

void Lexer::skip_space_and_comments() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      column_ = 1;
      ++pos_;
    } else if (is_space(c)) {
      ++column_;
      ++pos_;
    } else if (c == ';') {
      while (pos_ < text_.size() && text_[pos_] != '\n') {
        ++pos_;
        ++column_;
      }
    } else {
      return;
    }
  }
}

Token Lexer::next() {
  skip_space_and_comments();
  Token t;
  t.where = here();
  if (pos_ >= text_.size()) {
    t.kind = Token::Kind::End;
    return t;
  }
  const char c = text_[pos_];
  switch (c) {
    case '(':
      t.kind = Token::Kind::LParen;
      break;
    case ')':
      t.kind = Token::Kind::RParen;
      break;
    case '[':
      t.kind = Token::Kind::LBracket;
      break;
    case ']':
      t.kind = Token::Kind::RBracket;
      break;
    default: {
      t.kind = Token::Kind::Symbol;
      const std::size_t start = pos_;
      // A '?' always starts a new token, as in Fast Downward's reader: IPC's zenotravel writes
      // "(aircraft?a)" and every mainstream planner reads that as "(aircraft ?a)".
      while (pos_ < text_.size() && !is_delimiter(text_[pos_]) &&
             !(text_[pos_] == '?' && pos_ > start)) {
        ++pos_;
        ++column_;
      }
      t.text = text_.substr(start, pos_ - start);
      return t;
    }
  }
  ++pos_;
  ++column_;
  return t;
}

std::string SExpr::describe() const {
  std::string out;
  describe_into(*this, out);
  return is_symbol() ? "'" + out + "'" : out;
}

std::vector<SExpr> read_sexprs(const std::string& text, const std::string& file) {
  Lexer lexer(text, file);
  std::vector<SExpr> top;
  // Explicit stack instead of recursion: deeply nested input must not overflow the call stack.
  std::vector<SExpr> open;
  for (Token t = lexer.next(); t.kind != Token::Kind::End; t = lexer.next()) {
    switch (t.kind) {
      case Token::Kind::LParen:
      case Token::Kind::LBracket: {
        if (open.size() >= kMaxNesting) {
          throw ParseError(t.where,
                           "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
        }
        SExpr e;
        e.kind = t.kind == Token::Kind::LParen ? SExpr::Kind::List : SExpr::Kind::Bracket;
        e.where = t.where;
        open.push_back(std::move(e));
        break;
      }
      case Token::Kind::RParen:
      case Token::Kind::RBracket: {
        const bool paren = t.kind == Token::Kind::RParen;
        if (open.empty()) {
          throw ParseError(t.where, std::string("unexpected '") + (paren ? ')' : ']') +
                                        "' with no matching '" + (paren ? '(' : '[') + "'");
        }
        if (open.back().is_list() != paren) {
          throw ParseError(t.where, std::string("'") + (paren ? ')' : ']') + "' closes the '" +
                                        (open.back().is_list() ? '(' : '[') + "' opened at " +
                                        open.back().where.str() + "; expected '" +
                                        (open.back().is_list() ? ')' : ']') + "'");
        }
        SExpr done = std::move(open.back());
        open.pop_back();
        if (open.empty()) {
          top.push_back(std::move(done));
        } else {
          open.back().children.push_back(std::move(done));
        }
        break;
      }
      case Token::Kind::Symbol: {
        SExpr e;
        e.kind = SExpr::Kind::Symbol;
        e.lower = to_lower(t.text);
        e.text = std::move(t.text);
        e.where = t.where;
        if (open.empty()) {
          top.push_back(std::move(e));
        } else {
          open.back().children.push_back(std::move(e));
        }
        break;
      }
      case Token::Kind::End:
        break;
    }
  }
  if (!open.empty()) {
    const SExpr& unclosed = open.back();
    throw ParseError(unclosed.where, std::string("unexpected end of file: this '") +
                                         (unclosed.is_list() ? '(' : '[') +
                                         "' is never closed (expected '" +
                                         (unclosed.is_list() ? ')' : ']') + "')");
  }
  return top;
}

}  // namespace attache::symbolic
