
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
    PART = 34, CONFIRMED = 35, PROVISIONAL = 36, ANY = 37, ORDER = 38, BY = 39, 
    ASC = 40, DESC = 41, ALL = 42, SCENES = 43, LLARROW = 44, LARROW = 45, 
    RRARROW = 46, RARROW = 47, LE = 48, GE = 49, NE = 50, EQEQ = 51, LT = 52, 
    GT = 53, EQ = 54, MINUS = 55, STAR = 56, COLON = 57, COMMA = 58, SEMI = 59, 
    LBRACK = 60, RBRACK = 61, LBRACE = 62, RBRACE = 63, LPAREN = 64, RPAREN = 65, 
    ORDINAL = 66, FLOAT = 67, INT = 68, STRING = 69, NODEREF = 70, ID = 71, 
    WS = 72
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
