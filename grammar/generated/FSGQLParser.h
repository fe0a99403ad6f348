
// Generated from FSGQL.g4 by ANTLR 4.7.2

#pragma once


#include "antlr4-runtime.h"


namespace fsgql {


class  FSGQLParser : public antlr4::Parser {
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

  enum {
    RuleQuery = 0, RuleStatement = 1, RuleAnswer = 2, RuleSceneClause = 3, 
    RuleOrderClause = 4, RuleOrderKey = 5, RuleNodeRef = 6, RuleChain = 7, 
    RuleLink = 8, RuleArrow = 9, RuleEdgeFilter = 10, RuleEdgeCond = 11, 
    RuleChainTerm = 12, RuleTerm = 13, RulePattern = 14, RuleLabelWord = 15, 
    RuleAttrFilter = 16, RuleAttrCond = 17, RuleCmpOp = 18, RuleSignedNumber = 19, 
    RuleSelector = 20, RuleSelectorBody = 21, RuleIndex = 22, RulePredicates = 23, 
    RulePredOr = 24, RulePredAnd = 25, RulePredNot = 26, RulePredicate = 27, 
    RuleSpatialOp = 28, RuleDistance = 29, RuleReference = 30, RuleSoftKeyword = 31, 
    RuleAnyWord = 32
  };

  FSGQLParser(antlr4::TokenStream *input);
  ~FSGQLParser();

  virtual std::string getGrammarFileName() const override;
  virtual const antlr4::atn::ATN& getATN() const override { return _atn; };
  virtual const std::vector<std::string>& getTokenNames() const override { return _tokenNames; }; // deprecated: use vocabulary instead.
  virtual const std::vector<std::string>& getRuleNames() const override;
  virtual antlr4::dfa::Vocabulary& getVocabulary() const override;


  class QueryContext;
  class StatementContext;
  class AnswerContext;
  class SceneClauseContext;
  class OrderClauseContext;
  class OrderKeyContext;
  class NodeRefContext;
  class ChainContext;
  class LinkContext;
  class ArrowContext;
  class EdgeFilterContext;
  class EdgeCondContext;
  class ChainTermContext;
  class TermContext;
  class PatternContext;
  class LabelWordContext;
  class AttrFilterContext;
  class AttrCondContext;
  class CmpOpContext;
  class SignedNumberContext;
  class SelectorContext;
  class SelectorBodyContext;
  class IndexContext;
  class PredicatesContext;
  class PredOrContext;
  class PredAndContext;
  class PredNotContext;
  class PredicateContext;
  class SpatialOpContext;
  class DistanceContext;
  class ReferenceContext;
  class SoftKeywordContext;
  class AnyWordContext; 

  class  QueryContext : public antlr4::ParserRuleContext {
  public:
    QueryContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    StatementContext *statement();
    antlr4::tree::TerminalNode *EOF();
    antlr4::tree::TerminalNode *SEMI();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  QueryContext* query();

  class  StatementContext : public antlr4::ParserRuleContext {
  public:
    StatementContext(antlr4::ParserRuleContext *parent, size_t invokingState);
   
    StatementContext() = default;
    void copyFrom(StatementContext *context);
    using antlr4::ParserRuleContext::copyFrom;

    virtual size_t getRuleIndex() const override;

   
  };

  class  ExplainStatementContext : public StatementContext {
  public:
    ExplainStatementContext(StatementContext *ctx);

    antlr4::tree::TerminalNode *EXPLAIN();
    ChainContext *chain();
    AnswerContext *answer();
    antlr4::tree::TerminalNode *OF();
    OrderClauseContext *orderClause();
    SceneClauseContext *sceneClause();
    antlr4::tree::TerminalNode *FIND();
    antlr4::tree::TerminalNode *COUNT();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  PathStatementContext : public StatementContext {
  public:
    PathStatementContext(StatementContext *ctx);

    antlr4::tree::TerminalNode *PATH();
    NodeRefContext *nodeRef();
    SceneClauseContext *sceneClause();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  FindStatementContext : public StatementContext {
  public:
    FindStatementContext(StatementContext *ctx);

    antlr4::tree::TerminalNode *FIND();
    ChainContext *chain();
    AnswerContext *answer();
    antlr4::tree::TerminalNode *OF();
    OrderClauseContext *orderClause();
    SceneClauseContext *sceneClause();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  CountStatementContext : public StatementContext {
  public:
    CountStatementContext(StatementContext *ctx);

    antlr4::tree::TerminalNode *COUNT();
    ChainContext *chain();
    AnswerContext *answer();
    antlr4::tree::TerminalNode *OF();
    SceneClauseContext *sceneClause();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  ShowStatementContext : public StatementContext {
  public:
    ShowStatementContext(StatementContext *ctx);

    antlr4::tree::TerminalNode *SHOW();
    NodeRefContext *nodeRef();
    SceneClauseContext *sceneClause();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  BareStatementContext : public StatementContext {
  public:
    BareStatementContext(StatementContext *ctx);

    ChainContext *chain();
    OrderClauseContext *orderClause();
    SceneClauseContext *sceneClause();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  StatementContext* statement();

  class  AnswerContext : public antlr4::ParserRuleContext {
  public:
    antlr4::Token *role = nullptr;;
    AnswerContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    PatternContext *pattern();
    antlr4::tree::TerminalNode *COLON();
    antlr4::tree::TerminalNode *ID();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  AnswerContext* answer();

  class  SceneClauseContext : public antlr4::ParserRuleContext {
  public:
    SceneClauseContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *IN();
    antlr4::tree::TerminalNode *SCENE();
    antlr4::tree::TerminalNode *STRING();
    antlr4::tree::TerminalNode *ID();
    antlr4::tree::TerminalNode *INT();
    antlr4::tree::TerminalNode *ALL();
    antlr4::tree::TerminalNode *SCENES();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  SceneClauseContext* sceneClause();

  class  OrderClauseContext : public antlr4::ParserRuleContext {
  public:
    OrderClauseContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *ORDER();
    antlr4::tree::TerminalNode *BY();
    std::vector<OrderKeyContext *> orderKey();
    OrderKeyContext* orderKey(size_t i);
    std::vector<antlr4::tree::TerminalNode *> COMMA();
    antlr4::tree::TerminalNode* COMMA(size_t i);

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  OrderClauseContext* orderClause();

  class  OrderKeyContext : public antlr4::ParserRuleContext {
  public:
    OrderKeyContext(antlr4::ParserRuleContext *parent, size_t invokingState);
   
    OrderKeyContext() = default;
    void copyFrom(OrderKeyContext *context);
    using antlr4::ParserRuleContext::copyFrom;

    virtual size_t getRuleIndex() const override;

   
  };

  class  DirectionKeyContext : public OrderKeyContext {
  public:
    DirectionKeyContext(OrderKeyContext *ctx);

    antlr4::Token *from = nullptr;
    antlr4::Token *to = nullptr;
    std::vector<antlr4::tree::TerminalNode *> LEFT();
    antlr4::tree::TerminalNode* LEFT(size_t i);
    std::vector<antlr4::tree::TerminalNode *> RIGHT();
    antlr4::tree::TerminalNode* RIGHT(size_t i);
    std::vector<antlr4::tree::TerminalNode *> TOP();
    antlr4::tree::TerminalNode* TOP(size_t i);
    std::vector<antlr4::tree::TerminalNode *> BOTTOM();
    antlr4::tree::TerminalNode* BOTTOM(size_t i);
    antlr4::tree::TerminalNode *TO();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  ValueKeyContext : public OrderKeyContext {
  public:
    ValueKeyContext(OrderKeyContext *ctx);

    antlr4::Token *dir = nullptr;
    AnyWordContext *anyWord();
    antlr4::tree::TerminalNode *ASC();
    antlr4::tree::TerminalNode *DESC();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  OrderKeyContext* orderKey();

  class  NodeRefContext : public antlr4::ParserRuleContext {
  public:
    NodeRefContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *NODEREF();
    antlr4::tree::TerminalNode *INT();
    antlr4::tree::TerminalNode *STRING();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  NodeRefContext* nodeRef();

  class  ChainContext : public antlr4::ParserRuleContext {
  public:
    ChainContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    std::vector<ChainTermContext *> chainTerm();
    ChainTermContext* chainTerm(size_t i);
    std::vector<LinkContext *> link();
    LinkContext* link(size_t i);

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  ChainContext* chain();

  class  LinkContext : public antlr4::ParserRuleContext {
  public:
    LinkContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    ArrowContext *arrow();
    EdgeFilterContext *edgeFilter();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  LinkContext* link();

  class  ArrowContext : public antlr4::ParserRuleContext {
  public:
    ArrowContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *LARROW();
    antlr4::tree::TerminalNode *LLARROW();
    antlr4::tree::TerminalNode *RARROW();
    antlr4::tree::TerminalNode *RRARROW();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  ArrowContext* arrow();

  class  EdgeFilterContext : public antlr4::ParserRuleContext {
  public:
    EdgeFilterContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *LBRACK();
    std::vector<EdgeCondContext *> edgeCond();
    EdgeCondContext* edgeCond(size_t i);
    antlr4::tree::TerminalNode *RBRACK();
    std::vector<antlr4::tree::TerminalNode *> COMMA();
    antlr4::tree::TerminalNode* COMMA(size_t i);

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  EdgeFilterContext* edgeFilter();

  class  EdgeCondContext : public antlr4::ParserRuleContext {
  public:
    EdgeCondContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    AnyWordContext *anyWord();
    CmpOpContext *cmpOp();
    SignedNumberContext *signedNumber();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  EdgeCondContext* edgeCond();

  class  ChainTermContext : public antlr4::ParserRuleContext {
  public:
    ChainTermContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    TermContext *term();
    PredicatesContext *predicates();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  ChainTermContext* chainTerm();

  class  TermContext : public antlr4::ParserRuleContext {
  public:
    antlr4::Token *role = nullptr;;
    TermContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    PatternContext *pattern();
    antlr4::tree::TerminalNode *COLON();
    std::vector<AttrFilterContext *> attrFilter();
    AttrFilterContext* attrFilter(size_t i);
    std::vector<SelectorContext *> selector();
    SelectorContext* selector(size_t i);
    antlr4::tree::TerminalNode *ID();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  TermContext* term();

  class  PatternContext : public antlr4::ParserRuleContext {
  public:
    PatternContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *STAR();
    antlr4::tree::TerminalNode *EQ();
    antlr4::tree::TerminalNode *STRING();
    LabelWordContext *labelWord();
    antlr4::tree::TerminalNode *NODEREF();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  PatternContext* pattern();

  class  LabelWordContext : public antlr4::ParserRuleContext {
  public:
    LabelWordContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *ID();
    SoftKeywordContext *softKeyword();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  LabelWordContext* labelWord();

  class  AttrFilterContext : public antlr4::ParserRuleContext {
  public:
    AttrFilterContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *LBRACE();
    std::vector<AttrCondContext *> attrCond();
    AttrCondContext* attrCond(size_t i);
    antlr4::tree::TerminalNode *RBRACE();
    std::vector<antlr4::tree::TerminalNode *> COMMA();
    antlr4::tree::TerminalNode* COMMA(size_t i);
    std::vector<antlr4::tree::TerminalNode *> AND();
    antlr4::tree::TerminalNode* AND(size_t i);

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  AttrFilterContext* attrFilter();

  class  AttrCondContext : public antlr4::ParserRuleContext {
  public:
    AttrCondContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    AnyWordContext *anyWord();
    CmpOpContext *cmpOp();
    SignedNumberContext *signedNumber();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  AttrCondContext* attrCond();

  class  CmpOpContext : public antlr4::ParserRuleContext {
  public:
    CmpOpContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *LT();
    antlr4::tree::TerminalNode *LE();
    antlr4::tree::TerminalNode *GT();
    antlr4::tree::TerminalNode *GE();
    antlr4::tree::TerminalNode *EQ();
    antlr4::tree::TerminalNode *EQEQ();
    antlr4::tree::TerminalNode *NE();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  CmpOpContext* cmpOp();

  class  SignedNumberContext : public antlr4::ParserRuleContext {
  public:
    SignedNumberContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *INT();
    antlr4::tree::TerminalNode *FLOAT();
    antlr4::tree::TerminalNode *MINUS();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  SignedNumberContext* signedNumber();

  class  SelectorContext : public antlr4::ParserRuleContext {
  public:
    SelectorContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *LBRACK();
    SelectorBodyContext *selectorBody();
    antlr4::tree::TerminalNode *RBRACK();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  SelectorContext* selector();

  class  SelectorBodyContext : public antlr4::ParserRuleContext {
  public:
    SelectorBodyContext(antlr4::ParserRuleContext *parent, size_t invokingState);
   
    SelectorBodyContext() = default;
    void copyFrom(SelectorBodyContext *context);
    using antlr4::ParserRuleContext::copyFrom;

    virtual size_t getRuleIndex() const override;

   
  };

  class  FromSelectorContext : public SelectorBodyContext {
  public:
    FromSelectorContext(SelectorBodyContext *ctx);

    antlr4::Token *side = nullptr;
    IndexContext *index();
    antlr4::tree::TerminalNode *FROM();
    antlr4::tree::TerminalNode *TOP();
    antlr4::tree::TerminalNode *BOTTOM();
    antlr4::tree::TerminalNode *LEFT();
    antlr4::tree::TerminalNode *RIGHT();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  RowSelectorContext : public SelectorBodyContext {
  public:
    RowSelectorContext(SelectorBodyContext *ctx);

    antlr4::tree::TerminalNode *ROW();
    IndexContext *index();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  IndexSelectorContext : public SelectorBodyContext {
  public:
    IndexSelectorContext(SelectorBodyContext *ctx);

    IndexContext *index();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  ExtremeSelectorContext : public SelectorBodyContext {
  public:
    ExtremeSelectorContext(SelectorBodyContext *ctx);

    antlr4::tree::TerminalNode *TOP();
    antlr4::tree::TerminalNode *BOTTOM();
    antlr4::tree::TerminalNode *LEFTMOST();
    antlr4::tree::TerminalNode *RIGHTMOST();
    antlr4::tree::TerminalNode *MIDDLE();
    antlr4::tree::TerminalNode *FIRST();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  CornerSelectorContext : public SelectorBodyContext {
  public:
    CornerSelectorContext(SelectorBodyContext *ctx);

    antlr4::Token *vert = nullptr;
    antlr4::Token *horiz = nullptr;
    antlr4::tree::TerminalNode *TOP();
    antlr4::tree::TerminalNode *BOTTOM();
    antlr4::tree::TerminalNode *LEFT();
    antlr4::tree::TerminalNode *RIGHT();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  NamedColumnSelectorContext : public SelectorBodyContext {
  public:
    NamedColumnSelectorContext(SelectorBodyContext *ctx);

    antlr4::Token *which = nullptr;
    antlr4::tree::TerminalNode *COLUMN();
    antlr4::tree::TerminalNode *LEFT();
    antlr4::tree::TerminalNode *RIGHT();
    antlr4::tree::TerminalNode *MIDDLE();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  ColumnSelectorContext : public SelectorBodyContext {
  public:
    ColumnSelectorContext(SelectorBodyContext *ctx);

    antlr4::tree::TerminalNode *COLUMN();
    IndexContext *index();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  class  NamedRowSelectorContext : public SelectorBodyContext {
  public:
    NamedRowSelectorContext(SelectorBodyContext *ctx);

    antlr4::Token *which = nullptr;
    antlr4::tree::TerminalNode *ROW();
    antlr4::tree::TerminalNode *TOP();
    antlr4::tree::TerminalNode *BOTTOM();
    antlr4::tree::TerminalNode *MIDDLE();
    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
  };

  SelectorBodyContext* selectorBody();

  class  IndexContext : public antlr4::ParserRuleContext {
  public:
    IndexContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *INT();
    antlr4::tree::TerminalNode *MINUS();
    antlr4::tree::TerminalNode *ORDINAL();
    antlr4::tree::TerminalNode *LAST();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  IndexContext* index();

  class  PredicatesContext : public antlr4::ParserRuleContext {
  public:
    PredicatesContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    PredOrContext *predOr();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  PredicatesContext* predicates();

  class  PredOrContext : public antlr4::ParserRuleContext {
  public:
    PredOrContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    std::vector<PredAndContext *> predAnd();
    PredAndContext* predAnd(size_t i);
    std::vector<antlr4::tree::TerminalNode *> OR();
    antlr4::tree::TerminalNode* OR(size_t i);

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  PredOrContext* predOr();

  class  PredAndContext : public antlr4::ParserRuleContext {
  public:
    PredAndContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    std::vector<PredNotContext *> predNot();
    PredNotContext* predNot(size_t i);
    std::vector<antlr4::tree::TerminalNode *> AND();
    antlr4::tree::TerminalNode* AND(size_t i);

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  PredAndContext* predAnd();

  class  PredNotContext : public antlr4::ParserRuleContext {
  public:
    PredNotContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *NOT();
    PredNotContext *predNot();
    antlr4::tree::TerminalNode *LPAREN();
    PredOrContext *predOr();
    antlr4::tree::TerminalNode *RPAREN();
    PredicateContext *predicate();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  PredNotContext* predNot();

  class  PredicateContext : public antlr4::ParserRuleContext {
  public:
    PredicateContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    SpatialOpContext *spatialOp();
    ReferenceContext *reference();
    DistanceContext *distance();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  PredicateContext* predicate();

  class  SpatialOpContext : public antlr4::ParserRuleContext {
  public:
    SpatialOpContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *NEAR();
    antlr4::tree::TerminalNode *NEXT();
    antlr4::tree::TerminalNode *TO();
    antlr4::tree::TerminalNode *ON();
    antlr4::tree::TerminalNode *IN();
    antlr4::tree::TerminalNode *INSIDE();
    antlr4::tree::TerminalNode *ABOVE();
    antlr4::tree::TerminalNode *BELOW();
    antlr4::tree::TerminalNode *LEFT();
    antlr4::tree::TerminalNode *OF();
    antlr4::tree::TerminalNode *RIGHT();
    antlr4::tree::TerminalNode *NEAREST();
    antlr4::tree::TerminalNode *FARTHEST();
    antlr4::tree::TerminalNode *FROM();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  SpatialOpContext* spatialOp();

  class  DistanceContext : public antlr4::ParserRuleContext {
  public:
    antlr4::Token *unit = nullptr;;
    DistanceContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *LPAREN();
    antlr4::tree::TerminalNode *RPAREN();
    antlr4::tree::TerminalNode *INT();
    antlr4::tree::TerminalNode *FLOAT();
    antlr4::tree::TerminalNode *ID();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  DistanceContext* distance();

  class  ReferenceContext : public antlr4::ParserRuleContext {
  public:
    ReferenceContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    TermContext *term();
    antlr4::tree::TerminalNode *LPAREN();
    ChainContext *chain();
    antlr4::tree::TerminalNode *RPAREN();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  ReferenceContext* reference();

  class  SoftKeywordContext : public antlr4::ParserRuleContext {
  public:
    SoftKeywordContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *TOP();
    antlr4::tree::TerminalNode *BOTTOM();
    antlr4::tree::TerminalNode *MIDDLE();
    antlr4::tree::TerminalNode *LAST();
    antlr4::tree::TerminalNode *FIRST();
    antlr4::tree::TerminalNode *COLUMN();
    antlr4::tree::TerminalNode *ROW();
    antlr4::tree::TerminalNode *LEFTMOST();
    antlr4::tree::TerminalNode *RIGHTMOST();
    antlr4::tree::TerminalNode *FROM();
    antlr4::tree::TerminalNode *REMOTE();
    antlr4::tree::TerminalNode *PART();
    antlr4::tree::TerminalNode *CONFIRMED();
    antlr4::tree::TerminalNode *PROVISIONAL();
    antlr4::tree::TerminalNode *ANY();
    antlr4::tree::TerminalNode *ORDER();
    antlr4::tree::TerminalNode *BY();
    antlr4::tree::TerminalNode *ASC();
    antlr4::tree::TerminalNode *DESC();
    antlr4::tree::TerminalNode *ALL();
    antlr4::tree::TerminalNode *SCENES();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  SoftKeywordContext* softKeyword();

  class  AnyWordContext : public antlr4::ParserRuleContext {
  public:
    AnyWordContext(antlr4::ParserRuleContext *parent, size_t invokingState);
    virtual size_t getRuleIndex() const override;
    antlr4::tree::TerminalNode *ID();
    SoftKeywordContext *softKeyword();

    virtual antlrcpp::Any accept(antlr4::tree::ParseTreeVisitor *visitor) override;
   
  };

  AnyWordContext* anyWord();


private:
  static std::vector<antlr4::dfa::DFA> _decisionToDFA;
  static antlr4::atn::PredictionContextCache _sharedContextCache;
  static std::vector<std::string> _ruleNames;
  static std::vector<std::string> _tokenNames;

  static std::vector<std::string> _literalNames;
  static std::vector<std::string> _symbolicNames;
  static antlr4::dfa::Vocabulary _vocabulary;
  static antlr4::atn::ATN _atn;
  static std::vector<uint16_t> _serializedATN;


  struct Initializer {
    Initializer();
  };
  static Initializer _init;
};

}  // namespace fsgql
