#include <gtest/gtest.h>

#include "planner/symbolic/pddl_lexer.h"

namespace attache::symbolic {
namespace {

TEST(PddlLexer, TokensCarryLineAndColumn) {
  const std::string text = "(define ; comment (ignored\n  [checkTrue ?to]) x@Lib.so";
  Lexer lex(text, "f.pddl");
  Token t = lex.next();
  EXPECT_EQ(t.kind, Token::Kind::LParen);
  EXPECT_EQ(t.where.str(), "f.pddl:1:1");
  t = lex.next();
  EXPECT_EQ(t.text, "define");
  t = lex.next();
  EXPECT_EQ(t.kind, Token::Kind::LBracket);
  EXPECT_EQ(t.where.str(), "f.pddl:2:3");
  t = lex.next();
  EXPECT_EQ(t.text, "checkTrue");
  t = lex.next();
  EXPECT_EQ(t.text, "?to");
  EXPECT_EQ(t.where.column, 14);
  EXPECT_EQ(lex.next().kind, Token::Kind::RBracket);
  EXPECT_EQ(lex.next().kind, Token::Kind::RParen);
  t = lex.next();
  EXPECT_EQ(t.text, "x@Lib.so");  // case preserved in the token
  EXPECT_EQ(lex.next().kind, Token::Kind::End);
  EXPECT_EQ(lex.next().kind, Token::Kind::End);
}

TEST(PddlLexer, QuestionMarkStartsANewSymbol) {
  const auto top = read_sexprs("(aircraft?a)", "z.pddl");
  ASSERT_EQ(top.size(), 1u);
  ASSERT_EQ(top[0].children.size(), 2u);
  EXPECT_EQ(top[0].children[0].lower, "aircraft");
  EXPECT_EQ(top[0].children[1].lower, "?a");
  EXPECT_EQ(top[0].children[1].where.column, 10);
}

TEST(PddlLexer, SymbolsAreLowerCasedButKeepTheirText) {
  const auto top = read_sexprs("(AT Truck1)", "f");
  EXPECT_EQ(top[0].children[0].lower, "at");
  EXPECT_EQ(top[0].children[1].text, "Truck1");
  EXPECT_TRUE(top[0].is_form("at"));
}

TEST(PddlLexer, UnclosedParenPointsAtTheOpener) {
  try {
    read_sexprs("(define\n  (domain d)\n  (:predicates (p)", "d.pddl");
    FAIL() << "expected ParseError";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(),
                 "d.pddl:3:3: error: unexpected end of file: this '(' is never closed (expected "
                 "')')");
  }
}

TEST(PddlLexer, StrayAndMismatchedClosers) {
  EXPECT_THROW(read_sexprs("(a))", "f"), ParseError);
  try {
    read_sexprs("(a [b c)", "m.pddl");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(),
                 "m.pddl:1:8: error: ')' closes the '[' opened at m.pddl:1:4; expected ']'");
  }
  try {
    read_sexprs("x\n)", "s.pddl");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "s.pddl:2:1: error: unexpected ')' with no matching '('");
  }
}

TEST(PddlLexer, AbsurdNestingIsAnErrorNotACrash) {
  const std::string deep = std::string(100000, '(') + std::string(100000, ')');
  try {
    read_sexprs(deep, "deep");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "deep:1:1001: error: nesting deeper than 1000 levels");
  }
  const std::string fine = std::string(500, '(') + std::string(500, ')');
  EXPECT_EQ(read_sexprs(fine, "ok").size(), 1u);
}

}  // namespace
}  // namespace attache::symbolic
