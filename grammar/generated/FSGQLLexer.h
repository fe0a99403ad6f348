
// Generated from FSGQL.g4 by ANTLR 4.7.2

#pragma once


#include "antlr4-runtime.h"


namespace fsgql {


class  FSGQLLexer : public antlr4::Lexer {
public:
  enum {
    FIND = 1, COUNT = 2, EXPLAIN = 3, SHOW = 4, PATH = 5, IN = 6, SCENE = 7, 
    OF = 8, NEAR = 9, NEXT = 10, TO = 11, ON = 12, INSIDE = 13, ABOVE = 14, 
    BELOW = 15, LEFT = 16, RIGHT = 17, NEAREST = 18, FARTHEST = 19, FROM = 20, 
    AND = 21, OR = 22, NOT = 23, TOP = 24, BOTTOM = 25, MIDDLE = 26, LAST = 27, 
    FIRST = 28, LEFTMOST = 29, RIGHTMOST = 30, COLUMN = 31, ROW = 32, REMOTE = 33, 
    PART = 34, CONFIRMED = 35, PROVISIONAL = 36, ANY = 37, LLARROW = 38, 
    LARROW = 39, RRARROW = 40, RARROW = 41, LE = 42, GE = 43, NE = 44, EQEQ = 45, 
    LT = 46, GT = 47, EQ = 48, MINUS = 49, STAR = 50, COLON = 51, COMMA = 52, 
    SEMI = 53, LBRACK = 54, RBRACK = 55, LBRACE = 56, RBRACE = 57, LPAREN = 58, 
    RPAREN = 59, ORDINAL = 60, FLOAT = 61, INT = 62, STRING = 63, NODEREF = 64, 
    ID = 65, WS = 66
  };

  FSGQLLexer(antlr4::CharStream *input);
  ~FSGQLLexer();

  virtual std::string getGrammarFileName() const override;
  virtual const std::vector<std::string>& getRuleNames() const override;

  virtual const std::vector<std::string>& getChannelNames() const override;
  virtual const std::vector<std::string>& getModeNames() const override;
  virtual const std::vector<std::string>& getTokenNames() const override; // deprecated, use vocabulary instead
  virtual antlr4::dfa::Vocabulary& getVocabulary() const override;

  virtual const std::vector<uint16_t> getSerializedATN() const override;
  virtual const antlr4::atn::ATN& getATN() const override;

private:
  static std::vector<antlr4::dfa::DFA> _decisionToDFA;
  static antlr4::atn::PredictionContextCache _sharedContextCache;
  static std::vector<std::string> _ruleNames;
  static std::vector<std::string> _tokenNames;
  static std::vector<std::string> _channelNames;
  static std::vector<std::string> _modeNames;

  static std::vector<std::string> _literalNames;
  static std::vector<std::string> _symbolicNames;
  static antlr4::dfa::Vocabulary _vocabulary;
  static antlr4::atn::ATN _atn;
  static std::vector<uint16_t> _serializedATN;


  // Individual action functions triggered by action() above.

  // Individual semantic predicate functions triggered by sempred() above.

  struct Initializer {
    Initializer();
  };
  static Initializer _init;
};

}  // namespace fsgql
