#pragma once
// Tokenizer and s-expression reader for PDDL/M text. The parser works on the SExpr tree, so every
// later error can point at the exact token (file:line:column) it is about.

#include <string>
#include <vector>

#include "core/error.h"

namespace attache::symbolic {

/// One lexical token of PDDL/M.
struct Token {
  enum class Kind {
    LParen,    ///< (
    RParen,    ///< )
    LBracket,  ///< [  (PDDL/M module call)
    RBracket,  ///< ]
    Symbol,    ///< names, keywords (:action), variables (?x), numbers, operators, fn@lib.so
    End,       ///< end of input
  };
  Kind kind = Kind::End;
  std::string text;  ///< exactly as written (Symbol only)
  SourceLocation where;
};

/// Splits PDDL/M text into tokens. ';' starts a comment that runs to the end of the line.
/// Whitespace is any of space, tab, CR, LF, FF, VT. Columns count bytes (a tab is one column).
/// A '?' inside a word starts a new symbol ("aircraft?a" is "aircraft" "?a").
class Lexer {
 public:
  /// `text` must outlive the lexer. `file` is only used for locations.
  Lexer(const std::string& text, std::string file);

  /// The next token; Kind::End forever after the input is exhausted.
  Token next();

 private:
  void skip_space_and_comments();
  SourceLocation here() const;

  const std::string& text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

/// A node of the s-expression tree: a symbol, a parenthesised list or a bracketed module call.
struct SExpr {
  enum class Kind { Symbol, List, Bracket };
  Kind kind = Kind::Symbol;
  std::string text;   ///< Symbol: as written
  std::string lower;  ///< Symbol: lower-cased (PDDL is case-insensitive)
  std::vector<SExpr> children;
  SourceLocation where;  ///< the symbol's first character, or the opening '(' / '['

  bool is_symbol() const { return kind == Kind::Symbol; }
  bool is_list() const { return kind == Kind::List; }
  bool is_bracket() const { return kind == Kind::Bracket; }
  /// A symbol equal (case-insensitively) to `keyword`, which must be lower-case.
  bool is(const char* keyword) const { return kind == Kind::Symbol && lower == keyword; }
  /// A list whose first element is the symbol `keyword` (lower-case).
  bool is_form(const char* keyword) const {
    return kind == Kind::List && !children.empty() && children[0].is(keyword);
  }
  /// Short human-readable rendering for messages, e.g. "(at ?v ?l)" or "'foo'"; long lists are
  /// abbreviated.
  std::string describe() const;
};

/// Reads every top-level s-expression of `text`. Throws ParseError for an unclosed '(' or '['
/// (pointing at the opener), a stray ')' or ']', or a mismatched pair such as "( ... ]".
std::vector<SExpr> read_sexprs(const std::string& text, const std::string& file);

/// ASCII lower-casing (PDDL names are ASCII).
std::string to_lower(std::string s);

}  // namespace attache::symbolic
