
// Generated from FSGQL.g4 by ANTLR 4.7.2


#include "FSGQLVisitor.h"

#include "FSGQLParser.h"


using namespace antlrcpp;
using namespace fsgql;
using namespace antlr4;

FSGQLParser::FSGQLParser(TokenStream *input) : Parser(input) {
  _interpreter = new atn::ParserATNSimulator(this, _atn, _decisionToDFA, _sharedContextCache);
}

FSGQLParser::~FSGQLParser() {
  delete _interpreter;
}

std::string FSGQLParser::getGrammarFileName() const {
  return "FSGQL.g4";
}

const std::vector<std::string>& FSGQLParser::getRuleNames() const {
  return _ruleNames;
}

dfa::Vocabulary& FSGQLParser::getVocabulary() const {
  return _vocabulary;
}


//----------------- QueryContext ------------------------------------------------------------------

FSGQLParser::QueryContext::QueryContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::StatementContext* FSGQLParser::QueryContext::statement() {
  return getRuleContext<FSGQLParser::StatementContext>(0);
}

tree::TerminalNode* FSGQLParser::QueryContext::EOF() {
  return getToken(FSGQLParser::EOF, 0);
}

tree::TerminalNode* FSGQLParser::QueryContext::SEMI() {
  return getToken(FSGQLParser::SEMI, 0);
}


size_t FSGQLParser::QueryContext::getRuleIndex() const {
  return FSGQLParser::RuleQuery;
}

antlrcpp::Any FSGQLParser::QueryContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitQuery(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::QueryContext* FSGQLParser::query() {
  QueryContext *_localctx = _tracker.createInstance<QueryContext>(_ctx, getState());
  enterRule(_localctx, 0, FSGQLParser::RuleQuery);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(66);
    statement();
    setState(68);
    _errHandler->sync(this);

    _la = _input->LA(1);
    if (_la == FSGQLParser::SEMI) {
      setState(67);
      match(FSGQLParser::SEMI);
    }
    setState(70);
    match(FSGQLParser::EOF);
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- StatementContext ------------------------------------------------------------------

FSGQLParser::StatementContext::StatementContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}


size_t FSGQLParser::StatementContext::getRuleIndex() const {
  return FSGQLParser::RuleStatement;
}

void FSGQLParser::StatementContext::copyFrom(StatementContext *ctx) {
  ParserRuleContext::copyFrom(ctx);
}

//----------------- ExplainStatementContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::ExplainStatementContext::EXPLAIN() {
  return getToken(FSGQLParser::EXPLAIN, 0);
}

FSGQLParser::ChainContext* FSGQLParser::ExplainStatementContext::chain() {
  return getRuleContext<FSGQLParser::ChainContext>(0);
}

FSGQLParser::AnswerContext* FSGQLParser::ExplainStatementContext::answer() {
  return getRuleContext<FSGQLParser::AnswerContext>(0);
}

tree::TerminalNode* FSGQLParser::ExplainStatementContext::OF() {
  return getToken(FSGQLParser::OF, 0);
}

FSGQLParser::OrderClauseContext* FSGQLParser::ExplainStatementContext::orderClause() {
  return getRuleContext<FSGQLParser::OrderClauseContext>(0);
}

FSGQLParser::SceneClauseContext* FSGQLParser::ExplainStatementContext::sceneClause() {
  return getRuleContext<FSGQLParser::SceneClauseContext>(0);
}

tree::TerminalNode* FSGQLParser::ExplainStatementContext::FIND() {
  return getToken(FSGQLParser::FIND, 0);
}

tree::TerminalNode* FSGQLParser::ExplainStatementContext::COUNT() {
  return getToken(FSGQLParser::COUNT, 0);
}

FSGQLParser::ExplainStatementContext::ExplainStatementContext(StatementContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::ExplainStatementContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitExplainStatement(this);
  else
    return visitor->visitChildren(this);
}
//----------------- PathStatementContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::PathStatementContext::PATH() {
  return getToken(FSGQLParser::PATH, 0);
}

FSGQLParser::NodeRefContext* FSGQLParser::PathStatementContext::nodeRef() {
  return getRuleContext<FSGQLParser::NodeRefContext>(0);
}

FSGQLParser::SceneClauseContext* FSGQLParser::PathStatementContext::sceneClause() {
  return getRuleContext<FSGQLParser::SceneClauseContext>(0);
}

FSGQLParser::PathStatementContext::PathStatementContext(StatementContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::PathStatementContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitPathStatement(this);
  else
    return visitor->visitChildren(this);
}
//----------------- FindStatementContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::FindStatementContext::FIND() {
  return getToken(FSGQLParser::FIND, 0);
}

FSGQLParser::ChainContext* FSGQLParser::FindStatementContext::chain() {
  return getRuleContext<FSGQLParser::ChainContext>(0);
}

FSGQLParser::AnswerContext* FSGQLParser::FindStatementContext::answer() {
  return getRuleContext<FSGQLParser::AnswerContext>(0);
}

tree::TerminalNode* FSGQLParser::FindStatementContext::OF() {
  return getToken(FSGQLParser::OF, 0);
}

FSGQLParser::OrderClauseContext* FSGQLParser::FindStatementContext::orderClause() {
  return getRuleContext<FSGQLParser::OrderClauseContext>(0);
}

FSGQLParser::SceneClauseContext* FSGQLParser::FindStatementContext::sceneClause() {
  return getRuleContext<FSGQLParser::SceneClauseContext>(0);
}

FSGQLParser::FindStatementContext::FindStatementContext(StatementContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::FindStatementContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitFindStatement(this);
  else
    return visitor->visitChildren(this);
}
//----------------- CountStatementContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::CountStatementContext::COUNT() {
  return getToken(FSGQLParser::COUNT, 0);
}

FSGQLParser::ChainContext* FSGQLParser::CountStatementContext::chain() {
  return getRuleContext<FSGQLParser::ChainContext>(0);
}

FSGQLParser::AnswerContext* FSGQLParser::CountStatementContext::answer() {
  return getRuleContext<FSGQLParser::AnswerContext>(0);
}

tree::TerminalNode* FSGQLParser::CountStatementContext::OF() {
  return getToken(FSGQLParser::OF, 0);
}

FSGQLParser::SceneClauseContext* FSGQLParser::CountStatementContext::sceneClause() {
  return getRuleContext<FSGQLParser::SceneClauseContext>(0);
}

FSGQLParser::CountStatementContext::CountStatementContext(StatementContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::CountStatementContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitCountStatement(this);
  else
    return visitor->visitChildren(this);
}
//----------------- ShowStatementContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::ShowStatementContext::SHOW() {
  return getToken(FSGQLParser::SHOW, 0);
}

FSGQLParser::NodeRefContext* FSGQLParser::ShowStatementContext::nodeRef() {
  return getRuleContext<FSGQLParser::NodeRefContext>(0);
}

FSGQLParser::SceneClauseContext* FSGQLParser::ShowStatementContext::sceneClause() {
  return getRuleContext<FSGQLParser::SceneClauseContext>(0);
}

FSGQLParser::ShowStatementContext::ShowStatementContext(StatementContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::ShowStatementContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitShowStatement(this);
  else
    return visitor->visitChildren(this);
}
//----------------- BareStatementContext ------------------------------------------------------------------

FSGQLParser::ChainContext* FSGQLParser::BareStatementContext::chain() {
  return getRuleContext<FSGQLParser::ChainContext>(0);
}

FSGQLParser::OrderClauseContext* FSGQLParser::BareStatementContext::orderClause() {
  return getRuleContext<FSGQLParser::OrderClauseContext>(0);
}

FSGQLParser::SceneClauseContext* FSGQLParser::BareStatementContext::sceneClause() {
  return getRuleContext<FSGQLParser::SceneClauseContext>(0);
}

FSGQLParser::BareStatementContext::BareStatementContext(StatementContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::BareStatementContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitBareStatement(this);
  else
    return visitor->visitChildren(this);
}
FSGQLParser::StatementContext* FSGQLParser::statement() {
  StatementContext *_localctx = _tracker.createInstance<StatementContext>(_ctx, getState());
  enterRule(_localctx, 2, FSGQLParser::RuleStatement);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(128);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::FIND: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::FindStatementContext>(_localctx));
        enterOuterAlt(_localctx, 1);
        setState(72);
        match(FSGQLParser::FIND);
        setState(76);
        _errHandler->sync(this);

        switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 1, _ctx)) {
        case 1: {
          setState(73);
          answer();
          setState(74);
          match(FSGQLParser::OF);
          break;
        }

        }
        setState(78);
        chain();
        setState(80);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::ORDER) {
          setState(79);
          orderClause();
        }
        setState(83);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(82);
          sceneClause();
        }
        break;
      }

      case FSGQLParser::COUNT: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::CountStatementContext>(_localctx));
        enterOuterAlt(_localctx, 2);
        setState(85);
        match(FSGQLParser::COUNT);
        setState(89);
        _errHandler->sync(this);

        switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 4, _ctx)) {
        case 1: {
          setState(86);
          answer();
          setState(87);
          match(FSGQLParser::OF);
          break;
        }

        }
        setState(91);
        chain();
        setState(93);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(92);
          sceneClause();
        }
        break;
      }

      case FSGQLParser::EXPLAIN: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::ExplainStatementContext>(_localctx));
        enterOuterAlt(_localctx, 3);
        setState(95);
        match(FSGQLParser::EXPLAIN);
        setState(97);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::FIND

        || _la == FSGQLParser::COUNT) {
          setState(96);
          _la = _input->LA(1);
          if (!(_la == FSGQLParser::FIND

          || _la == FSGQLParser::COUNT)) {
          _errHandler->recoverInline(this);
          }
          else {
            _errHandler->reportMatch(this);
            consume();
          }
        }
        setState(102);
        _errHandler->sync(this);

        switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 7, _ctx)) {
        case 1: {
          setState(99);
          answer();
          setState(100);
          match(FSGQLParser::OF);
          break;
        }

        }
        setState(104);
        chain();
        setState(106);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::ORDER) {
          setState(105);
          orderClause();
        }
        setState(109);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(108);
          sceneClause();
        }
        break;
      }

      case FSGQLParser::SHOW: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::ShowStatementContext>(_localctx));
        enterOuterAlt(_localctx, 4);
        setState(111);
        match(FSGQLParser::SHOW);
        setState(112);
        nodeRef();
        setState(114);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(113);
          sceneClause();
        }
        break;
      }

      case FSGQLParser::PATH: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::PathStatementContext>(_localctx));
        enterOuterAlt(_localctx, 5);
        setState(116);
        match(FSGQLParser::PATH);
        setState(117);
        nodeRef();
        setState(119);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(118);
          sceneClause();
        }
        break;
      }

      case FSGQLParser::FROM:
      case FSGQLParser::TOP:
      case FSGQLParser::BOTTOM:
      case FSGQLParser::MIDDLE:
      case FSGQLParser::LAST:
      case FSGQLParser::FIRST:
      case FSGQLParser::LEFTMOST:
      case FSGQLParser::RIGHTMOST:
      case FSGQLParser::COLUMN:
      case FSGQLParser::ROW:
      case FSGQLParser::REMOTE:
      case FSGQLParser::PART:
      case FSGQLParser::CONFIRMED:
      case FSGQLParser::PROVISIONAL:
      case FSGQLParser::ANY:
      case FSGQLParser::ORDER:
      case FSGQLParser::BY:
      case FSGQLParser::ASC:
      case FSGQLParser::DESC:
      case FSGQLParser::ALL:
      case FSGQLParser::SCENES:
      case FSGQLParser::EQ:
      case FSGQLParser::STAR:
      case FSGQLParser::STRING:
      case FSGQLParser::NODEREF:
      case FSGQLParser::ID: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::BareStatementContext>(_localctx));
        enterOuterAlt(_localctx, 6);
        setState(121);
        chain();
        setState(123);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::ORDER) {
          setState(122);
          orderClause();
        }
        setState(126);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(125);
          sceneClause();
        }
        break;
      }

    default:
      throw NoViableAltException(this);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- AnswerContext ------------------------------------------------------------------

FSGQLParser::AnswerContext::AnswerContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::PatternContext* FSGQLParser::AnswerContext::pattern() {
  return getRuleContext<FSGQLParser::PatternContext>(0);
}

tree::TerminalNode* FSGQLParser::AnswerContext::COLON() {
  return getToken(FSGQLParser::COLON, 0);
}

tree::TerminalNode* FSGQLParser::AnswerContext::ID() {
  return getToken(FSGQLParser::ID, 0);
}


size_t FSGQLParser::AnswerContext::getRuleIndex() const {
  return FSGQLParser::RuleAnswer;
}

antlrcpp::Any FSGQLParser::AnswerContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitAnswer(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::AnswerContext* FSGQLParser::answer() {
  AnswerContext *_localctx = _tracker.createInstance<AnswerContext>(_ctx, getState());
  enterRule(_localctx, 4, FSGQLParser::RuleAnswer);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(132);
    _errHandler->sync(this);

    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 15, _ctx)) {
    case 1: {
      setState(130);
      dynamic_cast<AnswerContext *>(_localctx)->role = match(FSGQLParser::ID);
      setState(131);
      match(FSGQLParser::COLON);
      break;
    }

    }
    setState(134);
    pattern();
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- SceneClauseContext ------------------------------------------------------------------

FSGQLParser::SceneClauseContext::SceneClauseContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::SceneClauseContext::IN() {
  return getToken(FSGQLParser::IN, 0);
}

tree::TerminalNode* FSGQLParser::SceneClauseContext::SCENE() {
  return getToken(FSGQLParser::SCENE, 0);
}

tree::TerminalNode* FSGQLParser::SceneClauseContext::STRING() {
  return getToken(FSGQLParser::STRING, 0);
}

tree::TerminalNode* FSGQLParser::SceneClauseContext::ID() {
  return getToken(FSGQLParser::ID, 0);
}

tree::TerminalNode* FSGQLParser::SceneClauseContext::INT() {
  return getToken(FSGQLParser::INT, 0);
}

tree::TerminalNode* FSGQLParser::SceneClauseContext::ALL() {
  return getToken(FSGQLParser::ALL, 0);
}

tree::TerminalNode* FSGQLParser::SceneClauseContext::SCENES() {
  return getToken(FSGQLParser::SCENES, 0);
}


size_t FSGQLParser::SceneClauseContext::getRuleIndex() const {
  return FSGQLParser::RuleSceneClause;
}

antlrcpp::Any FSGQLParser::SceneClauseContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitSceneClause(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::SceneClauseContext* FSGQLParser::sceneClause() {
  SceneClauseContext *_localctx = _tracker.createInstance<SceneClauseContext>(_ctx, getState());
  enterRule(_localctx, 6, FSGQLParser::RuleSceneClause);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(142);
    _errHandler->sync(this);
    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 16, _ctx)) {
    case 1: {
      enterOuterAlt(_localctx, 1);
      setState(136);
      match(FSGQLParser::IN);
      setState(137);
      match(FSGQLParser::SCENE);
      setState(138);
      _la = _input->LA(1);
      if (!(((((_la - 68) & ~ 0x3fULL) == 0) &&
        ((1ULL << (_la - 68)) & ((1ULL << (FSGQLParser::INT - 68))
        | (1ULL << (FSGQLParser::STRING - 68))
        | (1ULL << (FSGQLParser::ID - 68)))) != 0))) {
      _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      break;
    }

    case 2: {
      enterOuterAlt(_localctx, 2);
      setState(139);
      match(FSGQLParser::IN);
      setState(140);
      match(FSGQLParser::ALL);
      setState(141);
      match(FSGQLParser::SCENES);
      break;
    }

    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- OrderClauseContext ------------------------------------------------------------------

FSGQLParser::OrderClauseContext::OrderClauseContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::OrderClauseContext::ORDER() {
  return getToken(FSGQLParser::ORDER, 0);
}

tree::TerminalNode* FSGQLParser::OrderClauseContext::BY() {
  return getToken(FSGQLParser::BY, 0);
}

std::vector<FSGQLParser::OrderKeyContext *> FSGQLParser::OrderClauseContext::orderKey() {
  return getRuleContexts<FSGQLParser::OrderKeyContext>();
}

FSGQLParser::OrderKeyContext* FSGQLParser::OrderClauseContext::orderKey(size_t i) {
  return getRuleContext<FSGQLParser::OrderKeyContext>(i);
}

std::vector<tree::TerminalNode *> FSGQLParser::OrderClauseContext::COMMA() {
  return getTokens(FSGQLParser::COMMA);
}

tree::TerminalNode* FSGQLParser::OrderClauseContext::COMMA(size_t i) {
  return getToken(FSGQLParser::COMMA, i);
}


size_t FSGQLParser::OrderClauseContext::getRuleIndex() const {
  return FSGQLParser::RuleOrderClause;
}

antlrcpp::Any FSGQLParser::OrderClauseContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitOrderClause(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::OrderClauseContext* FSGQLParser::orderClause() {
  OrderClauseContext *_localctx = _tracker.createInstance<OrderClauseContext>(_ctx, getState());
  enterRule(_localctx, 8, FSGQLParser::RuleOrderClause);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(144);
    match(FSGQLParser::ORDER);
    setState(145);
    match(FSGQLParser::BY);
    setState(146);
    orderKey();
    setState(151);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::COMMA) {
      setState(147);
      match(FSGQLParser::COMMA);
      setState(148);
      orderKey();
      setState(153);
      _errHandler->sync(this);
      _la = _input->LA(1);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- OrderKeyContext ------------------------------------------------------------------

FSGQLParser::OrderKeyContext::OrderKeyContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}


size_t FSGQLParser::OrderKeyContext::getRuleIndex() const {
  return FSGQLParser::RuleOrderKey;
}

void FSGQLParser::OrderKeyContext::copyFrom(OrderKeyContext *ctx) {
  ParserRuleContext::copyFrom(ctx);
}

//----------------- DirectionKeyContext ------------------------------------------------------------------

std::vector<tree::TerminalNode *> FSGQLParser::DirectionKeyContext::LEFT() {
  return getTokens(FSGQLParser::LEFT);
}

tree::TerminalNode* FSGQLParser::DirectionKeyContext::LEFT(size_t i) {
  return getToken(FSGQLParser::LEFT, i);
}

std::vector<tree::TerminalNode *> FSGQLParser::DirectionKeyContext::RIGHT() {
  return getTokens(FSGQLParser::RIGHT);
}

tree::TerminalNode* FSGQLParser::DirectionKeyContext::RIGHT(size_t i) {
  return getToken(FSGQLParser::RIGHT, i);
}

std::vector<tree::TerminalNode *> FSGQLParser::DirectionKeyContext::TOP() {
  return getTokens(FSGQLParser::TOP);
}

tree::TerminalNode* FSGQLParser::DirectionKeyContext::TOP(size_t i) {
  return getToken(FSGQLParser::TOP, i);
}

std::vector<tree::TerminalNode *> FSGQLParser::DirectionKeyContext::BOTTOM() {
  return getTokens(FSGQLParser::BOTTOM);
}

tree::TerminalNode* FSGQLParser::DirectionKeyContext::BOTTOM(size_t i) {
  return getToken(FSGQLParser::BOTTOM, i);
}

tree::TerminalNode* FSGQLParser::DirectionKeyContext::TO() {
  return getToken(FSGQLParser::TO, 0);
}

FSGQLParser::DirectionKeyContext::DirectionKeyContext(OrderKeyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::DirectionKeyContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitDirectionKey(this);
  else
    return visitor->visitChildren(this);
}
//----------------- ValueKeyContext ------------------------------------------------------------------

FSGQLParser::AnyWordContext* FSGQLParser::ValueKeyContext::anyWord() {
  return getRuleContext<FSGQLParser::AnyWordContext>(0);
}

tree::TerminalNode* FSGQLParser::ValueKeyContext::ASC() {
  return getToken(FSGQLParser::ASC, 0);
}

tree::TerminalNode* FSGQLParser::ValueKeyContext::DESC() {
  return getToken(FSGQLParser::DESC, 0);
}

FSGQLParser::ValueKeyContext::ValueKeyContext(OrderKeyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::ValueKeyContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitValueKey(this);
  else
    return visitor->visitChildren(this);
}
FSGQLParser::OrderKeyContext* FSGQLParser::orderKey() {
  OrderKeyContext *_localctx = _tracker.createInstance<OrderKeyContext>(_ctx, getState());
  enterRule(_localctx, 10, FSGQLParser::RuleOrderKey);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(163);
    _errHandler->sync(this);
    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 20, _ctx)) {
    case 1: {
      _localctx = dynamic_cast<OrderKeyContext *>(_tracker.createInstance<FSGQLParser::DirectionKeyContext>(_localctx));
      enterOuterAlt(_localctx, 1);
      setState(154);
      dynamic_cast<DirectionKeyContext *>(_localctx)->from = _input->LT(1);
      _la = _input->LA(1);
      if (!((((_la & ~ 0x3fULL) == 0) &&
        ((1ULL << _la) & ((1ULL << FSGQLParser::LEFT)
        | (1ULL << FSGQLParser::RIGHT)
        | (1ULL << FSGQLParser::TOP)
        | (1ULL << FSGQLParser::BOTTOM))) != 0))) {
        dynamic_cast<DirectionKeyContext *>(_localctx)->from = _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      setState(157);
      _errHandler->sync(this);

      _la = _input->LA(1);
      if (_la == FSGQLParser::TO) {
        setState(155);
        match(FSGQLParser::TO);
        setState(156);
        dynamic_cast<DirectionKeyContext *>(_localctx)->to = _input->LT(1);
        _la = _input->LA(1);
        if (!((((_la & ~ 0x3fULL) == 0) &&
          ((1ULL << _la) & ((1ULL << FSGQLParser::LEFT)
          | (1ULL << FSGQLParser::RIGHT)
          | (1ULL << FSGQLParser::TOP)
          | (1ULL << FSGQLParser::BOTTOM))) != 0))) {
          dynamic_cast<DirectionKeyContext *>(_localctx)->to = _errHandler->recoverInline(this);
        }
        else {
          _errHandler->reportMatch(this);
          consume();
        }
      }
      break;
    }

    case 2: {
      _localctx = dynamic_cast<OrderKeyContext *>(_tracker.createInstance<FSGQLParser::ValueKeyContext>(_localctx));
      enterOuterAlt(_localctx, 2);
      setState(159);
      anyWord();
      setState(161);
      _errHandler->sync(this);

      _la = _input->LA(1);
      if (_la == FSGQLParser::ASC

      || _la == FSGQLParser::DESC) {
        setState(160);
        dynamic_cast<ValueKeyContext *>(_localctx)->dir = _input->LT(1);
        _la = _input->LA(1);
        if (!(_la == FSGQLParser::ASC

        || _la == FSGQLParser::DESC)) {
          dynamic_cast<ValueKeyContext *>(_localctx)->dir = _errHandler->recoverInline(this);
        }
        else {
          _errHandler->reportMatch(this);
          consume();
        }
      }
      break;
    }

    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- NodeRefContext ------------------------------------------------------------------

FSGQLParser::NodeRefContext::NodeRefContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::NodeRefContext::NODEREF() {
  return getToken(FSGQLParser::NODEREF, 0);
}

tree::TerminalNode* FSGQLParser::NodeRefContext::INT() {
  return getToken(FSGQLParser::INT, 0);
}

tree::TerminalNode* FSGQLParser::NodeRefContext::STRING() {
  return getToken(FSGQLParser::STRING, 0);
}


size_t FSGQLParser::NodeRefContext::getRuleIndex() const {
  return FSGQLParser::RuleNodeRef;
}

antlrcpp::Any FSGQLParser::NodeRefContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitNodeRef(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::NodeRefContext* FSGQLParser::nodeRef() {
  NodeRefContext *_localctx = _tracker.createInstance<NodeRefContext>(_ctx, getState());
  enterRule(_localctx, 12, FSGQLParser::RuleNodeRef);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(165);
    _la = _input->LA(1);
    if (!(((((_la - 68) & ~ 0x3fULL) == 0) &&
      ((1ULL << (_la - 68)) & ((1ULL << (FSGQLParser::INT - 68))
      | (1ULL << (FSGQLParser::STRING - 68))
      | (1ULL << (FSGQLParser::NODEREF - 68)))) != 0))) {
    _errHandler->recoverInline(this);
    }
    else {
      _errHandler->reportMatch(this);
      consume();
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- ChainContext ------------------------------------------------------------------

FSGQLParser::ChainContext::ChainContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

std::vector<FSGQLParser::ChainTermContext *> FSGQLParser::ChainContext::chainTerm() {
  return getRuleContexts<FSGQLParser::ChainTermContext>();
}

FSGQLParser::ChainTermContext* FSGQLParser::ChainContext::chainTerm(size_t i) {
  return getRuleContext<FSGQLParser::ChainTermContext>(i);
}

std::vector<FSGQLParser::LinkContext *> FSGQLParser::ChainContext::link() {
  return getRuleContexts<FSGQLParser::LinkContext>();
}

FSGQLParser::LinkContext* FSGQLParser::ChainContext::link(size_t i) {
  return getRuleContext<FSGQLParser::LinkContext>(i);
}


size_t FSGQLParser::ChainContext::getRuleIndex() const {
  return FSGQLParser::RuleChain;
}

antlrcpp::Any FSGQLParser::ChainContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitChain(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::ChainContext* FSGQLParser::chain() {
  ChainContext *_localctx = _tracker.createInstance<ChainContext>(_ctx, getState());
  enterRule(_localctx, 14, FSGQLParser::RuleChain);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(167);
    chainTerm();
    setState(173);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while ((((_la & ~ 0x3fULL) == 0) &&
      ((1ULL << _la) & ((1ULL << FSGQLParser::LLARROW)
      | (1ULL << FSGQLParser::LARROW)
      | (1ULL << FSGQLParser::RRARROW)
      | (1ULL << FSGQLParser::RARROW))) != 0)) {
      setState(168);
      link();
      setState(169);
      chainTerm();
      setState(175);
      _errHandler->sync(this);
      _la = _input->LA(1);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- LinkContext ------------------------------------------------------------------

FSGQLParser::LinkContext::LinkContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::ArrowContext* FSGQLParser::LinkContext::arrow() {
  return getRuleContext<FSGQLParser::ArrowContext>(0);
}

FSGQLParser::EdgeFilterContext* FSGQLParser::LinkContext::edgeFilter() {
  return getRuleContext<FSGQLParser::EdgeFilterContext>(0);
}


size_t FSGQLParser::LinkContext::getRuleIndex() const {
  return FSGQLParser::RuleLink;
}

antlrcpp::Any FSGQLParser::LinkContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitLink(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::LinkContext* FSGQLParser::link() {
  LinkContext *_localctx = _tracker.createInstance<LinkContext>(_ctx, getState());
  enterRule(_localctx, 16, FSGQLParser::RuleLink);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(176);
    arrow();
    setState(178);
    _errHandler->sync(this);

    _la = _input->LA(1);
    if (_la == FSGQLParser::LBRACK) {
      setState(177);
      edgeFilter();
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- ArrowContext ------------------------------------------------------------------

FSGQLParser::ArrowContext::ArrowContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::ArrowContext::LARROW() {
  return getToken(FSGQLParser::LARROW, 0);
}

tree::TerminalNode* FSGQLParser::ArrowContext::LLARROW() {
  return getToken(FSGQLParser::LLARROW, 0);
}

tree::TerminalNode* FSGQLParser::ArrowContext::RARROW() {
  return getToken(FSGQLParser::RARROW, 0);
}

tree::TerminalNode* FSGQLParser::ArrowContext::RRARROW() {
  return getToken(FSGQLParser::RRARROW, 0);
}


size_t FSGQLParser::ArrowContext::getRuleIndex() const {
  return FSGQLParser::RuleArrow;
}

antlrcpp::Any FSGQLParser::ArrowContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitArrow(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::ArrowContext* FSGQLParser::arrow() {
  ArrowContext *_localctx = _tracker.createInstance<ArrowContext>(_ctx, getState());
  enterRule(_localctx, 18, FSGQLParser::RuleArrow);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(180);
    _la = _input->LA(1);
    if (!((((_la & ~ 0x3fULL) == 0) &&
      ((1ULL << _la) & ((1ULL << FSGQLParser::LLARROW)
      | (1ULL << FSGQLParser::LARROW)
      | (1ULL << FSGQLParser::RRARROW)
      | (1ULL << FSGQLParser::RARROW))) != 0))) {
    _errHandler->recoverInline(this);
    }
    else {
      _errHandler->reportMatch(this);
      consume();
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- EdgeFilterContext ------------------------------------------------------------------

FSGQLParser::EdgeFilterContext::EdgeFilterContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::EdgeFilterContext::LBRACK() {
  return getToken(FSGQLParser::LBRACK, 0);
}

std::vector<FSGQLParser::EdgeCondContext *> FSGQLParser::EdgeFilterContext::edgeCond() {
  return getRuleContexts<FSGQLParser::EdgeCondContext>();
}

FSGQLParser::EdgeCondContext* FSGQLParser::EdgeFilterContext::edgeCond(size_t i) {
  return getRuleContext<FSGQLParser::EdgeCondContext>(i);
}

tree::TerminalNode* FSGQLParser::EdgeFilterContext::RBRACK() {
  return getToken(FSGQLParser::RBRACK, 0);
}

std::vector<tree::TerminalNode *> FSGQLParser::EdgeFilterContext::COMMA() {
  return getTokens(FSGQLParser::COMMA);
}

tree::TerminalNode* FSGQLParser::EdgeFilterContext::COMMA(size_t i) {
  return getToken(FSGQLParser::COMMA, i);
}


size_t FSGQLParser::EdgeFilterContext::getRuleIndex() const {
  return FSGQLParser::RuleEdgeFilter;
}

antlrcpp::Any FSGQLParser::EdgeFilterContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitEdgeFilter(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::EdgeFilterContext* FSGQLParser::edgeFilter() {
  EdgeFilterContext *_localctx = _tracker.createInstance<EdgeFilterContext>(_ctx, getState());
  enterRule(_localctx, 20, FSGQLParser::RuleEdgeFilter);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(182);
    match(FSGQLParser::LBRACK);
    setState(183);
    edgeCond();
    setState(188);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::COMMA) {
      setState(184);
      match(FSGQLParser::COMMA);
      setState(185);
      edgeCond();
      setState(190);
      _errHandler->sync(this);
      _la = _input->LA(1);
    }
    setState(191);
    match(FSGQLParser::RBRACK);
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- EdgeCondContext ------------------------------------------------------------------

FSGQLParser::EdgeCondContext::EdgeCondContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::AnyWordContext* FSGQLParser::EdgeCondContext::anyWord() {
  return getRuleContext<FSGQLParser::AnyWordContext>(0);
}

FSGQLParser::CmpOpContext* FSGQLParser::EdgeCondContext::cmpOp() {
  return getRuleContext<FSGQLParser::CmpOpContext>(0);
}

FSGQLParser::SignedNumberContext* FSGQLParser::EdgeCondContext::signedNumber() {
  return getRuleContext<FSGQLParser::SignedNumberContext>(0);
}


size_t FSGQLParser::EdgeCondContext::getRuleIndex() const {
  return FSGQLParser::RuleEdgeCond;
}

antlrcpp::Any FSGQLParser::EdgeCondContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitEdgeCond(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::EdgeCondContext* FSGQLParser::edgeCond() {
  EdgeCondContext *_localctx = _tracker.createInstance<EdgeCondContext>(_ctx, getState());
  enterRule(_localctx, 22, FSGQLParser::RuleEdgeCond);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(193);
    anyWord();
    setState(197);
    _errHandler->sync(this);

    _la = _input->LA(1);
    if ((((_la & ~ 0x3fULL) == 0) &&
      ((1ULL << _la) & ((1ULL << FSGQLParser::LE)
      | (1ULL << FSGQLParser::GE)
      | (1ULL << FSGQLParser::NE)
      | (1ULL << FSGQLParser::EQEQ)
      | (1ULL << FSGQLParser::LT)
      | (1ULL << FSGQLParser::GT)
      | (1ULL << FSGQLParser::EQ))) != 0)) {
      setState(194);
      cmpOp();
      setState(195);
      signedNumber();
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- ChainTermContext ------------------------------------------------------------------

FSGQLParser::ChainTermContext::ChainTermContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::TermContext* FSGQLParser::ChainTermContext::term() {
  return getRuleContext<FSGQLParser::TermContext>(0);
}

FSGQLParser::PredicatesContext* FSGQLParser::ChainTermContext::predicates() {
  return getRuleContext<FSGQLParser::PredicatesContext>(0);
}


size_t FSGQLParser::ChainTermContext::getRuleIndex() const {
  return FSGQLParser::RuleChainTerm;
}

antlrcpp::Any FSGQLParser::ChainTermContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitChainTerm(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::ChainTermContext* FSGQLParser::chainTerm() {
  ChainTermContext *_localctx = _tracker.createInstance<ChainTermContext>(_ctx, getState());
  enterRule(_localctx, 24, FSGQLParser::RuleChainTerm);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(199);
    term();
    setState(201);
    _errHandler->sync(this);

    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 25, _ctx)) {
    case 1: {
      setState(200);
      predicates();
      break;
    }

    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- TermContext ------------------------------------------------------------------

FSGQLParser::TermContext::TermContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::PatternContext* FSGQLParser::TermContext::pattern() {
  return getRuleContext<FSGQLParser::PatternContext>(0);
}

tree::TerminalNode* FSGQLParser::TermContext::COLON() {
  return getToken(FSGQLParser::COLON, 0);
}

std::vector<FSGQLParser::AttrFilterContext *> FSGQLParser::TermContext::attrFilter() {
  return getRuleContexts<FSGQLParser::AttrFilterContext>();
}

FSGQLParser::AttrFilterContext* FSGQLParser::TermContext::attrFilter(size_t i) {
  return getRuleContext<FSGQLParser::AttrFilterContext>(i);
}

std::vector<FSGQLParser::SelectorContext *> FSGQLParser::TermContext::selector() {
  return getRuleContexts<FSGQLParser::SelectorContext>();
}

FSGQLParser::SelectorContext* FSGQLParser::TermContext::selector(size_t i) {
  return getRuleContext<FSGQLParser::SelectorContext>(i);
}

tree::TerminalNode* FSGQLParser::TermContext::ID() {
  return getToken(FSGQLParser::ID, 0);
}


size_t FSGQLParser::TermContext::getRuleIndex() const {
  return FSGQLParser::RuleTerm;
}

antlrcpp::Any FSGQLParser::TermContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitTerm(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::TermContext* FSGQLParser::term() {
  TermContext *_localctx = _tracker.createInstance<TermContext>(_ctx, getState());
  enterRule(_localctx, 26, FSGQLParser::RuleTerm);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(205);
    _errHandler->sync(this);

    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 26, _ctx)) {
    case 1: {
      setState(203);
      dynamic_cast<TermContext *>(_localctx)->role = match(FSGQLParser::ID);
      setState(204);
      match(FSGQLParser::COLON);
      break;
    }

    }
    setState(207);
    pattern();
    setState(212);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::LBRACK

    || _la == FSGQLParser::LBRACE) {
      setState(210);
      _errHandler->sync(this);
      switch (_input->LA(1)) {
        case FSGQLParser::LBRACE: {
          setState(208);
          attrFilter();
          break;
        }

        case FSGQLParser::LBRACK: {
          setState(209);
          selector();
          break;
        }

      default:
        throw NoViableAltException(this);
      }
      setState(214);
      _errHandler->sync(this);
      _la = _input->LA(1);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- PatternContext ------------------------------------------------------------------

FSGQLParser::PatternContext::PatternContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::PatternContext::STAR() {
  return getToken(FSGQLParser::STAR, 0);
}

tree::TerminalNode* FSGQLParser::PatternContext::EQ() {
  return getToken(FSGQLParser::EQ, 0);
}

tree::TerminalNode* FSGQLParser::PatternContext::STRING() {
  return getToken(FSGQLParser::STRING, 0);
}

FSGQLParser::LabelWordContext* FSGQLParser::PatternContext::labelWord() {
  return getRuleContext<FSGQLParser::LabelWordContext>(0);
}

tree::TerminalNode* FSGQLParser::PatternContext::NODEREF() {
  return getToken(FSGQLParser::NODEREF, 0);
}


size_t FSGQLParser::PatternContext::getRuleIndex() const {
  return FSGQLParser::RulePattern;
}

antlrcpp::Any FSGQLParser::PatternContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitPattern(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::PatternContext* FSGQLParser::pattern() {
  PatternContext *_localctx = _tracker.createInstance<PatternContext>(_ctx, getState());
  enterRule(_localctx, 28, FSGQLParser::RulePattern);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(224);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::STAR: {
        enterOuterAlt(_localctx, 1);
        setState(215);
        match(FSGQLParser::STAR);
        break;
      }

      case FSGQLParser::EQ: {
        enterOuterAlt(_localctx, 2);
        setState(216);
        match(FSGQLParser::EQ);
        setState(219);
        _errHandler->sync(this);
        switch (_input->LA(1)) {
          case FSGQLParser::STRING: {
            setState(217);
            match(FSGQLParser::STRING);
            break;
          }

          case FSGQLParser::FROM:
          case FSGQLParser::TOP:
          case FSGQLParser::BOTTOM:
          case FSGQLParser::MIDDLE:
          case FSGQLParser::LAST:
          case FSGQLParser::FIRST:
          case FSGQLParser::LEFTMOST:
          case FSGQLParser::RIGHTMOST:
          case FSGQLParser::COLUMN:
          case FSGQLParser::ROW:
          case FSGQLParser::REMOTE:
          case FSGQLParser::PART:
          case FSGQLParser::CONFIRMED:
          case FSGQLParser::PROVISIONAL:
          case FSGQLParser::ANY:
          case FSGQLParser::ORDER:
          case FSGQLParser::BY:
          case FSGQLParser::ASC:
          case FSGQLParser::DESC:
          case FSGQLParser::ALL:
          case FSGQLParser::SCENES:
          case FSGQLParser::ID: {
            setState(218);
            labelWord();
            break;
          }

        default:
          throw NoViableAltException(this);
        }
        break;
      }

      case FSGQLParser::STRING: {
        enterOuterAlt(_localctx, 3);
        setState(221);
        match(FSGQLParser::STRING);
        break;
      }

      case FSGQLParser::FROM:
      case FSGQLParser::TOP:
      case FSGQLParser::BOTTOM:
      case FSGQLParser::MIDDLE:
      case FSGQLParser::LAST:
      case FSGQLParser::FIRST:
      case FSGQLParser::LEFTMOST:
      case FSGQLParser::RIGHTMOST:
      case FSGQLParser::COLUMN:
      case FSGQLParser::ROW:
      case FSGQLParser::REMOTE:
      case FSGQLParser::PART:
      case FSGQLParser::CONFIRMED:
      case FSGQLParser::PROVISIONAL:
      case FSGQLParser::ANY:
      case FSGQLParser::ORDER:
      case FSGQLParser::BY:
      case FSGQLParser::ASC:
      case FSGQLParser::DESC:
      case FSGQLParser::ALL:
      case FSGQLParser::SCENES:
      case FSGQLParser::ID: {
        enterOuterAlt(_localctx, 4);
        setState(222);
        labelWord();
        break;
      }

      case FSGQLParser::NODEREF: {
        enterOuterAlt(_localctx, 5);
        setState(223);
        match(FSGQLParser::NODEREF);
        break;
      }

    default:
      throw NoViableAltException(this);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- LabelWordContext ------------------------------------------------------------------

FSGQLParser::LabelWordContext::LabelWordContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::LabelWordContext::ID() {
  return getToken(FSGQLParser::ID, 0);
}

FSGQLParser::SoftKeywordContext* FSGQLParser::LabelWordContext::softKeyword() {
  return getRuleContext<FSGQLParser::SoftKeywordContext>(0);
}


size_t FSGQLParser::LabelWordContext::getRuleIndex() const {
  return FSGQLParser::RuleLabelWord;
}

antlrcpp::Any FSGQLParser::LabelWordContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitLabelWord(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::LabelWordContext* FSGQLParser::labelWord() {
  LabelWordContext *_localctx = _tracker.createInstance<LabelWordContext>(_ctx, getState());
  enterRule(_localctx, 30, FSGQLParser::RuleLabelWord);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(228);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::ID: {
        enterOuterAlt(_localctx, 1);
        setState(226);
        match(FSGQLParser::ID);
        break;
      }

      case FSGQLParser::FROM:
      case FSGQLParser::TOP:
      case FSGQLParser::BOTTOM:
      case FSGQLParser::MIDDLE:
      case FSGQLParser::LAST:
      case FSGQLParser::FIRST:
      case FSGQLParser::LEFTMOST:
      case FSGQLParser::RIGHTMOST:
      case FSGQLParser::COLUMN:
      case FSGQLParser::ROW:
      case FSGQLParser::REMOTE:
      case FSGQLParser::PART:
      case FSGQLParser::CONFIRMED:
      case FSGQLParser::PROVISIONAL:
      case FSGQLParser::ANY:
      case FSGQLParser::ORDER:
      case FSGQLParser::BY:
      case FSGQLParser::ASC:
      case FSGQLParser::DESC:
      case FSGQLParser::ALL:
      case FSGQLParser::SCENES: {
        enterOuterAlt(_localctx, 2);
        setState(227);
        softKeyword();
        break;
      }

    default:
      throw NoViableAltException(this);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- AttrFilterContext ------------------------------------------------------------------

FSGQLParser::AttrFilterContext::AttrFilterContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::AttrFilterContext::LBRACE() {
  return getToken(FSGQLParser::LBRACE, 0);
}

std::vector<FSGQLParser::AttrCondContext *> FSGQLParser::AttrFilterContext::attrCond() {
  return getRuleContexts<FSGQLParser::AttrCondContext>();
}

FSGQLParser::AttrCondContext* FSGQLParser::AttrFilterContext::attrCond(size_t i) {
  return getRuleContext<FSGQLParser::AttrCondContext>(i);
}

tree::TerminalNode* FSGQLParser::AttrFilterContext::RBRACE() {
  return getToken(FSGQLParser::RBRACE, 0);
}

std::vector<tree::TerminalNode *> FSGQLParser::AttrFilterContext::COMMA() {
  return getTokens(FSGQLParser::COMMA);
}

tree::TerminalNode* FSGQLParser::AttrFilterContext::COMMA(size_t i) {
  return getToken(FSGQLParser::COMMA, i);
}

std::vector<tree::TerminalNode *> FSGQLParser::AttrFilterContext::AND() {
  return getTokens(FSGQLParser::AND);
}

tree::TerminalNode* FSGQLParser::AttrFilterContext::AND(size_t i) {
  return getToken(FSGQLParser::AND, i);
}


size_t FSGQLParser::AttrFilterContext::getRuleIndex() const {
  return FSGQLParser::RuleAttrFilter;
}

antlrcpp::Any FSGQLParser::AttrFilterContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitAttrFilter(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::AttrFilterContext* FSGQLParser::attrFilter() {
  AttrFilterContext *_localctx = _tracker.createInstance<AttrFilterContext>(_ctx, getState());
  enterRule(_localctx, 32, FSGQLParser::RuleAttrFilter);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(230);
    match(FSGQLParser::LBRACE);
    setState(231);
    attrCond();
    setState(236);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::AND

    || _la == FSGQLParser::COMMA) {
      setState(232);
      _la = _input->LA(1);
      if (!(_la == FSGQLParser::AND

      || _la == FSGQLParser::COMMA)) {
      _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      setState(233);
      attrCond();
      setState(238);
      _errHandler->sync(this);
      _la = _input->LA(1);
    }
    setState(239);
    match(FSGQLParser::RBRACE);
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- AttrCondContext ------------------------------------------------------------------

FSGQLParser::AttrCondContext::AttrCondContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::AnyWordContext* FSGQLParser::AttrCondContext::anyWord() {
  return getRuleContext<FSGQLParser::AnyWordContext>(0);
}

FSGQLParser::CmpOpContext* FSGQLParser::AttrCondContext::cmpOp() {
  return getRuleContext<FSGQLParser::CmpOpContext>(0);
}

FSGQLParser::SignedNumberContext* FSGQLParser::AttrCondContext::signedNumber() {
  return getRuleContext<FSGQLParser::SignedNumberContext>(0);
}


size_t FSGQLParser::AttrCondContext::getRuleIndex() const {
  return FSGQLParser::RuleAttrCond;
}

antlrcpp::Any FSGQLParser::AttrCondContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitAttrCond(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::AttrCondContext* FSGQLParser::attrCond() {
  AttrCondContext *_localctx = _tracker.createInstance<AttrCondContext>(_ctx, getState());
  enterRule(_localctx, 34, FSGQLParser::RuleAttrCond);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(241);
    anyWord();
    setState(242);
    cmpOp();
    setState(243);
    signedNumber();
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- CmpOpContext ------------------------------------------------------------------

FSGQLParser::CmpOpContext::CmpOpContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::CmpOpContext::LT() {
  return getToken(FSGQLParser::LT, 0);
}

tree::TerminalNode* FSGQLParser::CmpOpContext::LE() {
  return getToken(FSGQLParser::LE, 0);
}

tree::TerminalNode* FSGQLParser::CmpOpContext::GT() {
  return getToken(FSGQLParser::GT, 0);
}

tree::TerminalNode* FSGQLParser::CmpOpContext::GE() {
  return getToken(FSGQLParser::GE, 0);
}

tree::TerminalNode* FSGQLParser::CmpOpContext::EQ() {
  return getToken(FSGQLParser::EQ, 0);
}

tree::TerminalNode* FSGQLParser::CmpOpContext::EQEQ() {
  return getToken(FSGQLParser::EQEQ, 0);
}

tree::TerminalNode* FSGQLParser::CmpOpContext::NE() {
  return getToken(FSGQLParser::NE, 0);
}


size_t FSGQLParser::CmpOpContext::getRuleIndex() const {
  return FSGQLParser::RuleCmpOp;
}

antlrcpp::Any FSGQLParser::CmpOpContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitCmpOp(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::CmpOpContext* FSGQLParser::cmpOp() {
  CmpOpContext *_localctx = _tracker.createInstance<CmpOpContext>(_ctx, getState());
  enterRule(_localctx, 36, FSGQLParser::RuleCmpOp);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(245);
    _la = _input->LA(1);
    if (!((((_la & ~ 0x3fULL) == 0) &&
      ((1ULL << _la) & ((1ULL << FSGQLParser::LE)
      | (1ULL << FSGQLParser::GE)
      | (1ULL << FSGQLParser::NE)
      | (1ULL << FSGQLParser::EQEQ)
      | (1ULL << FSGQLParser::LT)
      | (1ULL << FSGQLParser::GT)
      | (1ULL << FSGQLParser::EQ))) != 0))) {
    _errHandler->recoverInline(this);
    }
    else {
      _errHandler->reportMatch(this);
      consume();
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- SignedNumberContext ------------------------------------------------------------------

FSGQLParser::SignedNumberContext::SignedNumberContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::SignedNumberContext::INT() {
  return getToken(FSGQLParser::INT, 0);
}

tree::TerminalNode* FSGQLParser::SignedNumberContext::FLOAT() {
  return getToken(FSGQLParser::FLOAT, 0);
}

tree::TerminalNode* FSGQLParser::SignedNumberContext::MINUS() {
  return getToken(FSGQLParser::MINUS, 0);
}


size_t FSGQLParser::SignedNumberContext::getRuleIndex() const {
  return FSGQLParser::RuleSignedNumber;
}

antlrcpp::Any FSGQLParser::SignedNumberContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitSignedNumber(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::SignedNumberContext* FSGQLParser::signedNumber() {
  SignedNumberContext *_localctx = _tracker.createInstance<SignedNumberContext>(_ctx, getState());
  enterRule(_localctx, 38, FSGQLParser::RuleSignedNumber);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(248);
    _errHandler->sync(this);

    _la = _input->LA(1);
    if (_la == FSGQLParser::MINUS) {
      setState(247);
      match(FSGQLParser::MINUS);
    }
    setState(250);
    _la = _input->LA(1);
    if (!(_la == FSGQLParser::FLOAT

    || _la == FSGQLParser::INT)) {
    _errHandler->recoverInline(this);
    }
    else {
      _errHandler->reportMatch(this);
      consume();
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- SelectorContext ------------------------------------------------------------------

FSGQLParser::SelectorContext::SelectorContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::SelectorContext::LBRACK() {
  return getToken(FSGQLParser::LBRACK, 0);
}

FSGQLParser::SelectorBodyContext* FSGQLParser::SelectorContext::selectorBody() {
  return getRuleContext<FSGQLParser::SelectorBodyContext>(0);
}

tree::TerminalNode* FSGQLParser::SelectorContext::RBRACK() {
  return getToken(FSGQLParser::RBRACK, 0);
}


size_t FSGQLParser::SelectorContext::getRuleIndex() const {
  return FSGQLParser::RuleSelector;
}

antlrcpp::Any FSGQLParser::SelectorContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitSelector(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::SelectorContext* FSGQLParser::selector() {
  SelectorContext *_localctx = _tracker.createInstance<SelectorContext>(_ctx, getState());
  enterRule(_localctx, 40, FSGQLParser::RuleSelector);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(252);
    match(FSGQLParser::LBRACK);
    setState(253);
    selectorBody();
    setState(254);
    match(FSGQLParser::RBRACK);
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- SelectorBodyContext ------------------------------------------------------------------

FSGQLParser::SelectorBodyContext::SelectorBodyContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}


size_t FSGQLParser::SelectorBodyContext::getRuleIndex() const {
  return FSGQLParser::RuleSelectorBody;
}

void FSGQLParser::SelectorBodyContext::copyFrom(SelectorBodyContext *ctx) {
  ParserRuleContext::copyFrom(ctx);
}

//----------------- FromSelectorContext ------------------------------------------------------------------

FSGQLParser::IndexContext* FSGQLParser::FromSelectorContext::index() {
  return getRuleContext<FSGQLParser::IndexContext>(0);
}

tree::TerminalNode* FSGQLParser::FromSelectorContext::FROM() {
  return getToken(FSGQLParser::FROM, 0);
}

tree::TerminalNode* FSGQLParser::FromSelectorContext::TOP() {
  return getToken(FSGQLParser::TOP, 0);
}

tree::TerminalNode* FSGQLParser::FromSelectorContext::BOTTOM() {
  return getToken(FSGQLParser::BOTTOM, 0);
}

tree::TerminalNode* FSGQLParser::FromSelectorContext::LEFT() {
  return getToken(FSGQLParser::LEFT, 0);
}

tree::TerminalNode* FSGQLParser::FromSelectorContext::RIGHT() {
  return getToken(FSGQLParser::RIGHT, 0);
}

FSGQLParser::FromSelectorContext::FromSelectorContext(SelectorBodyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::FromSelectorContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitFromSelector(this);
  else
    return visitor->visitChildren(this);
}
//----------------- RowSelectorContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::RowSelectorContext::ROW() {
  return getToken(FSGQLParser::ROW, 0);
}

FSGQLParser::IndexContext* FSGQLParser::RowSelectorContext::index() {
  return getRuleContext<FSGQLParser::IndexContext>(0);
}

FSGQLParser::RowSelectorContext::RowSelectorContext(SelectorBodyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::RowSelectorContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitRowSelector(this);
  else
    return visitor->visitChildren(this);
}
//----------------- IndexSelectorContext ------------------------------------------------------------------

FSGQLParser::IndexContext* FSGQLParser::IndexSelectorContext::index() {
  return getRuleContext<FSGQLParser::IndexContext>(0);
}

FSGQLParser::IndexSelectorContext::IndexSelectorContext(SelectorBodyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::IndexSelectorContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitIndexSelector(this);
  else
    return visitor->visitChildren(this);
}
//----------------- ExtremeSelectorContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::ExtremeSelectorContext::TOP() {
  return getToken(FSGQLParser::TOP, 0);
}

tree::TerminalNode* FSGQLParser::ExtremeSelectorContext::BOTTOM() {
  return getToken(FSGQLParser::BOTTOM, 0);
}

tree::TerminalNode* FSGQLParser::ExtremeSelectorContext::LEFTMOST() {
  return getToken(FSGQLParser::LEFTMOST, 0);
}

tree::TerminalNode* FSGQLParser::ExtremeSelectorContext::RIGHTMOST() {
  return getToken(FSGQLParser::RIGHTMOST, 0);
}

tree::TerminalNode* FSGQLParser::ExtremeSelectorContext::MIDDLE() {
  return getToken(FSGQLParser::MIDDLE, 0);
}

tree::TerminalNode* FSGQLParser::ExtremeSelectorContext::FIRST() {
  return getToken(FSGQLParser::FIRST, 0);
}

FSGQLParser::ExtremeSelectorContext::ExtremeSelectorContext(SelectorBodyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::ExtremeSelectorContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitExtremeSelector(this);
  else
    return visitor->visitChildren(this);
}
//----------------- CornerSelectorContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::CornerSelectorContext::TOP() {
  return getToken(FSGQLParser::TOP, 0);
}

tree::TerminalNode* FSGQLParser::CornerSelectorContext::BOTTOM() {
  return getToken(FSGQLParser::BOTTOM, 0);
}

tree::TerminalNode* FSGQLParser::CornerSelectorContext::LEFT() {
  return getToken(FSGQLParser::LEFT, 0);
}

tree::TerminalNode* FSGQLParser::CornerSelectorContext::RIGHT() {
  return getToken(FSGQLParser::RIGHT, 0);
}

FSGQLParser::CornerSelectorContext::CornerSelectorContext(SelectorBodyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::CornerSelectorContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitCornerSelector(this);
  else
    return visitor->visitChildren(this);
}
//----------------- NamedColumnSelectorContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::NamedColumnSelectorContext::COLUMN() {
  return getToken(FSGQLParser::COLUMN, 0);
}

tree::TerminalNode* FSGQLParser::NamedColumnSelectorContext::LEFT() {
  return getToken(FSGQLParser::LEFT, 0);
}

tree::TerminalNode* FSGQLParser::NamedColumnSelectorContext::RIGHT() {
  return getToken(FSGQLParser::RIGHT, 0);
}

tree::TerminalNode* FSGQLParser::NamedColumnSelectorContext::MIDDLE() {
  return getToken(FSGQLParser::MIDDLE, 0);
}

FSGQLParser::NamedColumnSelectorContext::NamedColumnSelectorContext(SelectorBodyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::NamedColumnSelectorContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitNamedColumnSelector(this);
  else
    return visitor->visitChildren(this);
}
//----------------- ColumnSelectorContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::ColumnSelectorContext::COLUMN() {
  return getToken(FSGQLParser::COLUMN, 0);
}

FSGQLParser::IndexContext* FSGQLParser::ColumnSelectorContext::index() {
  return getRuleContext<FSGQLParser::IndexContext>(0);
}

FSGQLParser::ColumnSelectorContext::ColumnSelectorContext(SelectorBodyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::ColumnSelectorContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitColumnSelector(this);
  else
    return visitor->visitChildren(this);
}
//----------------- NamedRowSelectorContext ------------------------------------------------------------------

tree::TerminalNode* FSGQLParser::NamedRowSelectorContext::ROW() {
  return getToken(FSGQLParser::ROW, 0);
}

tree::TerminalNode* FSGQLParser::NamedRowSelectorContext::TOP() {
  return getToken(FSGQLParser::TOP, 0);
}

tree::TerminalNode* FSGQLParser::NamedRowSelectorContext::BOTTOM() {
  return getToken(FSGQLParser::BOTTOM, 0);
}

tree::TerminalNode* FSGQLParser::NamedRowSelectorContext::MIDDLE() {
  return getToken(FSGQLParser::MIDDLE, 0);
}

FSGQLParser::NamedRowSelectorContext::NamedRowSelectorContext(SelectorBodyContext *ctx) { copyFrom(ctx); }

antlrcpp::Any FSGQLParser::NamedRowSelectorContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitNamedRowSelector(this);
  else
    return visitor->visitChildren(this);
}
FSGQLParser::SelectorBodyContext* FSGQLParser::selectorBody() {
  SelectorBodyContext *_localctx = _tracker.createInstance<SelectorBodyContext>(_ctx, getState());
  enterRule(_localctx, 42, FSGQLParser::RuleSelectorBody);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(272);
    _errHandler->sync(this);
    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 34, _ctx)) {
    case 1: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::IndexSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 1);
      setState(256);
      index();
      break;
    }

    case 2: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::ExtremeSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 2);
      setState(257);
      _la = _input->LA(1);
      if (!((((_la & ~ 0x3fULL) == 0) &&
        ((1ULL << _la) & ((1ULL << FSGQLParser::TOP)
        | (1ULL << FSGQLParser::BOTTOM)
        | (1ULL << FSGQLParser::MIDDLE)
        | (1ULL << FSGQLParser::FIRST)
        | (1ULL << FSGQLParser::LEFTMOST)
        | (1ULL << FSGQLParser::RIGHTMOST))) != 0))) {
      _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      break;
    }

    case 3: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::FromSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 3);
      setState(258);
      index();
      setState(259);
      match(FSGQLParser::FROM);
      setState(260);
      dynamic_cast<FromSelectorContext *>(_localctx)->side = _input->LT(1);
      _la = _input->LA(1);
      if (!((((_la & ~ 0x3fULL) == 0) &&
        ((1ULL << _la) & ((1ULL << FSGQLParser::LEFT)
        | (1ULL << FSGQLParser::RIGHT)
        | (1ULL << FSGQLParser::TOP)
        | (1ULL << FSGQLParser::BOTTOM))) != 0))) {
        dynamic_cast<FromSelectorContext *>(_localctx)->side = _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      break;
    }

    case 4: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::CornerSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 4);
      setState(262);
      dynamic_cast<CornerSelectorContext *>(_localctx)->vert = _input->LT(1);
      _la = _input->LA(1);
      if (!(_la == FSGQLParser::TOP

      || _la == FSGQLParser::BOTTOM)) {
        dynamic_cast<CornerSelectorContext *>(_localctx)->vert = _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      setState(263);
      dynamic_cast<CornerSelectorContext *>(_localctx)->horiz = _input->LT(1);
      _la = _input->LA(1);
      if (!(_la == FSGQLParser::LEFT

      || _la == FSGQLParser::RIGHT)) {
        dynamic_cast<CornerSelectorContext *>(_localctx)->horiz = _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      break;
    }

    case 5: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::NamedColumnSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 5);
      setState(264);
      dynamic_cast<NamedColumnSelectorContext *>(_localctx)->which = _input->LT(1);
      _la = _input->LA(1);
      if (!((((_la & ~ 0x3fULL) == 0) &&
        ((1ULL << _la) & ((1ULL << FSGQLParser::LEFT)
        | (1ULL << FSGQLParser::RIGHT)
        | (1ULL << FSGQLParser::MIDDLE))) != 0))) {
        dynamic_cast<NamedColumnSelectorContext *>(_localctx)->which = _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      setState(265);
      match(FSGQLParser::COLUMN);
      break;
    }

    case 6: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::ColumnSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 6);
      setState(266);
      match(FSGQLParser::COLUMN);
      setState(267);
      index();
      break;
    }

    case 7: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::NamedRowSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 7);
      setState(268);
      dynamic_cast<NamedRowSelectorContext *>(_localctx)->which = _input->LT(1);
      _la = _input->LA(1);
      if (!((((_la & ~ 0x3fULL) == 0) &&
        ((1ULL << _la) & ((1ULL << FSGQLParser::TOP)
        | (1ULL << FSGQLParser::BOTTOM)
        | (1ULL << FSGQLParser::MIDDLE))) != 0))) {
        dynamic_cast<NamedRowSelectorContext *>(_localctx)->which = _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      setState(269);
      match(FSGQLParser::ROW);
      break;
    }

    case 8: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::RowSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 8);
      setState(270);
      match(FSGQLParser::ROW);
      setState(271);
      index();
      break;
    }

    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- IndexContext ------------------------------------------------------------------

FSGQLParser::IndexContext::IndexContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::IndexContext::INT() {
  return getToken(FSGQLParser::INT, 0);
}

tree::TerminalNode* FSGQLParser::IndexContext::MINUS() {
  return getToken(FSGQLParser::MINUS, 0);
}

tree::TerminalNode* FSGQLParser::IndexContext::ORDINAL() {
  return getToken(FSGQLParser::ORDINAL, 0);
}

tree::TerminalNode* FSGQLParser::IndexContext::LAST() {
  return getToken(FSGQLParser::LAST, 0);
}


size_t FSGQLParser::IndexContext::getRuleIndex() const {
  return FSGQLParser::RuleIndex;
}

antlrcpp::Any FSGQLParser::IndexContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitIndex(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::IndexContext* FSGQLParser::index() {
  IndexContext *_localctx = _tracker.createInstance<IndexContext>(_ctx, getState());
  enterRule(_localctx, 44, FSGQLParser::RuleIndex);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(280);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::MINUS:
      case FSGQLParser::INT: {
        enterOuterAlt(_localctx, 1);
        setState(275);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::MINUS) {
          setState(274);
          match(FSGQLParser::MINUS);
        }
        setState(277);
        match(FSGQLParser::INT);
        break;
      }

      case FSGQLParser::ORDINAL: {
        enterOuterAlt(_localctx, 2);
        setState(278);
        match(FSGQLParser::ORDINAL);
        break;
      }

      case FSGQLParser::LAST: {
        enterOuterAlt(_localctx, 3);
        setState(279);
        match(FSGQLParser::LAST);
        break;
      }

    default:
      throw NoViableAltException(this);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- PredicatesContext ------------------------------------------------------------------

FSGQLParser::PredicatesContext::PredicatesContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::PredOrContext* FSGQLParser::PredicatesContext::predOr() {
  return getRuleContext<FSGQLParser::PredOrContext>(0);
}


size_t FSGQLParser::PredicatesContext::getRuleIndex() const {
  return FSGQLParser::RulePredicates;
}

antlrcpp::Any FSGQLParser::PredicatesContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitPredicates(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::PredicatesContext* FSGQLParser::predicates() {
  PredicatesContext *_localctx = _tracker.createInstance<PredicatesContext>(_ctx, getState());
  enterRule(_localctx, 46, FSGQLParser::RulePredicates);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(282);
    predOr();
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- PredOrContext ------------------------------------------------------------------

FSGQLParser::PredOrContext::PredOrContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

std::vector<FSGQLParser::PredAndContext *> FSGQLParser::PredOrContext::predAnd() {
  return getRuleContexts<FSGQLParser::PredAndContext>();
}

FSGQLParser::PredAndContext* FSGQLParser::PredOrContext::predAnd(size_t i) {
  return getRuleContext<FSGQLParser::PredAndContext>(i);
}

std::vector<tree::TerminalNode *> FSGQLParser::PredOrContext::OR() {
  return getTokens(FSGQLParser::OR);
}

tree::TerminalNode* FSGQLParser::PredOrContext::OR(size_t i) {
  return getToken(FSGQLParser::OR, i);
}


size_t FSGQLParser::PredOrContext::getRuleIndex() const {
  return FSGQLParser::RulePredOr;
}

antlrcpp::Any FSGQLParser::PredOrContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitPredOr(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::PredOrContext* FSGQLParser::predOr() {
  PredOrContext *_localctx = _tracker.createInstance<PredOrContext>(_ctx, getState());
  enterRule(_localctx, 48, FSGQLParser::RulePredOr);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(284);
    predAnd();
    setState(289);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::OR) {
      setState(285);
      match(FSGQLParser::OR);
      setState(286);
      predAnd();
      setState(291);
      _errHandler->sync(this);
      _la = _input->LA(1);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- PredAndContext ------------------------------------------------------------------

FSGQLParser::PredAndContext::PredAndContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

std::vector<FSGQLParser::PredNotContext *> FSGQLParser::PredAndContext::predNot() {
  return getRuleContexts<FSGQLParser::PredNotContext>();
}

FSGQLParser::PredNotContext* FSGQLParser::PredAndContext::predNot(size_t i) {
  return getRuleContext<FSGQLParser::PredNotContext>(i);
}

std::vector<tree::TerminalNode *> FSGQLParser::PredAndContext::AND() {
  return getTokens(FSGQLParser::AND);
}

tree::TerminalNode* FSGQLParser::PredAndContext::AND(size_t i) {
  return getToken(FSGQLParser::AND, i);
}


size_t FSGQLParser::PredAndContext::getRuleIndex() const {
  return FSGQLParser::RulePredAnd;
}

antlrcpp::Any FSGQLParser::PredAndContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitPredAnd(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::PredAndContext* FSGQLParser::predAnd() {
  PredAndContext *_localctx = _tracker.createInstance<PredAndContext>(_ctx, getState());
  enterRule(_localctx, 50, FSGQLParser::RulePredAnd);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(292);
    predNot();
    setState(297);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::AND) {
      setState(293);
      match(FSGQLParser::AND);
      setState(294);
      predNot();
      setState(299);
      _errHandler->sync(this);
      _la = _input->LA(1);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- PredNotContext ------------------------------------------------------------------

FSGQLParser::PredNotContext::PredNotContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::PredNotContext::NOT() {
  return getToken(FSGQLParser::NOT, 0);
}

FSGQLParser::PredNotContext* FSGQLParser::PredNotContext::predNot() {
  return getRuleContext<FSGQLParser::PredNotContext>(0);
}

tree::TerminalNode* FSGQLParser::PredNotContext::LPAREN() {
  return getToken(FSGQLParser::LPAREN, 0);
}

FSGQLParser::PredOrContext* FSGQLParser::PredNotContext::predOr() {
  return getRuleContext<FSGQLParser::PredOrContext>(0);
}

tree::TerminalNode* FSGQLParser::PredNotContext::RPAREN() {
  return getToken(FSGQLParser::RPAREN, 0);
}

FSGQLParser::PredicateContext* FSGQLParser::PredNotContext::predicate() {
  return getRuleContext<FSGQLParser::PredicateContext>(0);
}


size_t FSGQLParser::PredNotContext::getRuleIndex() const {
  return FSGQLParser::RulePredNot;
}

antlrcpp::Any FSGQLParser::PredNotContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitPredNot(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::PredNotContext* FSGQLParser::predNot() {
  PredNotContext *_localctx = _tracker.createInstance<PredNotContext>(_ctx, getState());
  enterRule(_localctx, 52, FSGQLParser::RulePredNot);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(307);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::NOT: {
        enterOuterAlt(_localctx, 1);
        setState(300);
        match(FSGQLParser::NOT);
        setState(301);
        predNot();
        break;
      }

      case FSGQLParser::LPAREN: {
        enterOuterAlt(_localctx, 2);
        setState(302);
        match(FSGQLParser::LPAREN);
        setState(303);
        predOr();
        setState(304);
        match(FSGQLParser::RPAREN);
        break;
      }

      case FSGQLParser::IN:
      case FSGQLParser::NEAR:
      case FSGQLParser::NEXT:
      case FSGQLParser::ON:
      case FSGQLParser::INSIDE:
      case FSGQLParser::ABOVE:
      case FSGQLParser::BELOW:
      case FSGQLParser::LEFT:
      case FSGQLParser::RIGHT:
      case FSGQLParser::NEAREST:
      case FSGQLParser::FARTHEST: {
        enterOuterAlt(_localctx, 3);
        setState(306);
        predicate();
        break;
      }

    default:
      throw NoViableAltException(this);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- PredicateContext ------------------------------------------------------------------

FSGQLParser::PredicateContext::PredicateContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::SpatialOpContext* FSGQLParser::PredicateContext::spatialOp() {
  return getRuleContext<FSGQLParser::SpatialOpContext>(0);
}

FSGQLParser::ReferenceContext* FSGQLParser::PredicateContext::reference() {
  return getRuleContext<FSGQLParser::ReferenceContext>(0);
}

FSGQLParser::DistanceContext* FSGQLParser::PredicateContext::distance() {
  return getRuleContext<FSGQLParser::DistanceContext>(0);
}


size_t FSGQLParser::PredicateContext::getRuleIndex() const {
  return FSGQLParser::RulePredicate;
}

antlrcpp::Any FSGQLParser::PredicateContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitPredicate(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::PredicateContext* FSGQLParser::predicate() {
  PredicateContext *_localctx = _tracker.createInstance<PredicateContext>(_ctx, getState());
  enterRule(_localctx, 54, FSGQLParser::RulePredicate);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(309);
    spatialOp();
    setState(311);
    _errHandler->sync(this);

    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 40, _ctx)) {
    case 1: {
      setState(310);
      distance();
      break;
    }

    }
    setState(313);
    reference();
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- SpatialOpContext ------------------------------------------------------------------

FSGQLParser::SpatialOpContext::SpatialOpContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::NEAR() {
  return getToken(FSGQLParser::NEAR, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::NEXT() {
  return getToken(FSGQLParser::NEXT, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::TO() {
  return getToken(FSGQLParser::TO, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::ON() {
  return getToken(FSGQLParser::ON, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::IN() {
  return getToken(FSGQLParser::IN, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::INSIDE() {
  return getToken(FSGQLParser::INSIDE, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::ABOVE() {
  return getToken(FSGQLParser::ABOVE, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::BELOW() {
  return getToken(FSGQLParser::BELOW, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::LEFT() {
  return getToken(FSGQLParser::LEFT, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::OF() {
  return getToken(FSGQLParser::OF, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::RIGHT() {
  return getToken(FSGQLParser::RIGHT, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::NEAREST() {
  return getToken(FSGQLParser::NEAREST, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::FARTHEST() {
  return getToken(FSGQLParser::FARTHEST, 0);
}

tree::TerminalNode* FSGQLParser::SpatialOpContext::FROM() {
  return getToken(FSGQLParser::FROM, 0);
}


size_t FSGQLParser::SpatialOpContext::getRuleIndex() const {
  return FSGQLParser::RuleSpatialOp;
}

antlrcpp::Any FSGQLParser::SpatialOpContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitSpatialOp(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::SpatialOpContext* FSGQLParser::spatialOp() {
  SpatialOpContext *_localctx = _tracker.createInstance<SpatialOpContext>(_ctx, getState());
  enterRule(_localctx, 56, FSGQLParser::RuleSpatialOp);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(333);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::NEAR: {
        enterOuterAlt(_localctx, 1);
        setState(315);
        match(FSGQLParser::NEAR);
        break;
      }

      case FSGQLParser::NEXT: {
        enterOuterAlt(_localctx, 2);
        setState(316);
        match(FSGQLParser::NEXT);
        setState(317);
        match(FSGQLParser::TO);
        break;
      }

      case FSGQLParser::ON: {
        enterOuterAlt(_localctx, 3);
        setState(318);
        match(FSGQLParser::ON);
        break;
      }

      case FSGQLParser::IN: {
        enterOuterAlt(_localctx, 4);
        setState(319);
        match(FSGQLParser::IN);
        break;
      }

      case FSGQLParser::INSIDE: {
        enterOuterAlt(_localctx, 5);
        setState(320);
        match(FSGQLParser::INSIDE);
        break;
      }

      case FSGQLParser::ABOVE: {
        enterOuterAlt(_localctx, 6);
        setState(321);
        match(FSGQLParser::ABOVE);
        break;
      }

      case FSGQLParser::BELOW: {
        enterOuterAlt(_localctx, 7);
        setState(322);
        match(FSGQLParser::BELOW);
        break;
      }

      case FSGQLParser::LEFT: {
        enterOuterAlt(_localctx, 8);
        setState(323);
        match(FSGQLParser::LEFT);
        setState(324);
        match(FSGQLParser::OF);
        break;
      }

      case FSGQLParser::RIGHT: {
        enterOuterAlt(_localctx, 9);
        setState(325);
        match(FSGQLParser::RIGHT);
        setState(326);
        match(FSGQLParser::OF);
        break;
      }

      case FSGQLParser::NEAREST: {
        enterOuterAlt(_localctx, 10);
        setState(327);
        match(FSGQLParser::NEAREST);
        setState(329);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::TO) {
          setState(328);
          match(FSGQLParser::TO);
        }
        break;
      }

      case FSGQLParser::FARTHEST: {
        enterOuterAlt(_localctx, 11);
        setState(331);
        match(FSGQLParser::FARTHEST);
        setState(332);
        match(FSGQLParser::FROM);
        break;
      }

    default:
      throw NoViableAltException(this);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- DistanceContext ------------------------------------------------------------------

FSGQLParser::DistanceContext::DistanceContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::DistanceContext::LPAREN() {
  return getToken(FSGQLParser::LPAREN, 0);
}

tree::TerminalNode* FSGQLParser::DistanceContext::RPAREN() {
  return getToken(FSGQLParser::RPAREN, 0);
}

tree::TerminalNode* FSGQLParser::DistanceContext::INT() {
  return getToken(FSGQLParser::INT, 0);
}

tree::TerminalNode* FSGQLParser::DistanceContext::FLOAT() {
  return getToken(FSGQLParser::FLOAT, 0);
}

tree::TerminalNode* FSGQLParser::DistanceContext::ID() {
  return getToken(FSGQLParser::ID, 0);
}


size_t FSGQLParser::DistanceContext::getRuleIndex() const {
  return FSGQLParser::RuleDistance;
}

antlrcpp::Any FSGQLParser::DistanceContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitDistance(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::DistanceContext* FSGQLParser::distance() {
  DistanceContext *_localctx = _tracker.createInstance<DistanceContext>(_ctx, getState());
  enterRule(_localctx, 58, FSGQLParser::RuleDistance);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(335);
    match(FSGQLParser::LPAREN);
    setState(336);
    _la = _input->LA(1);
    if (!(_la == FSGQLParser::FLOAT

    || _la == FSGQLParser::INT)) {
    _errHandler->recoverInline(this);
    }
    else {
      _errHandler->reportMatch(this);
      consume();
    }
    setState(338);
    _errHandler->sync(this);

    _la = _input->LA(1);
    if (_la == FSGQLParser::ID) {
      setState(337);
      dynamic_cast<DistanceContext *>(_localctx)->unit = match(FSGQLParser::ID);
    }
    setState(340);
    match(FSGQLParser::RPAREN);
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- ReferenceContext ------------------------------------------------------------------

FSGQLParser::ReferenceContext::ReferenceContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

FSGQLParser::TermContext* FSGQLParser::ReferenceContext::term() {
  return getRuleContext<FSGQLParser::TermContext>(0);
}

tree::TerminalNode* FSGQLParser::ReferenceContext::LPAREN() {
  return getToken(FSGQLParser::LPAREN, 0);
}

FSGQLParser::ChainContext* FSGQLParser::ReferenceContext::chain() {
  return getRuleContext<FSGQLParser::ChainContext>(0);
}

tree::TerminalNode* FSGQLParser::ReferenceContext::RPAREN() {
  return getToken(FSGQLParser::RPAREN, 0);
}


size_t FSGQLParser::ReferenceContext::getRuleIndex() const {
  return FSGQLParser::RuleReference;
}

antlrcpp::Any FSGQLParser::ReferenceContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitReference(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::ReferenceContext* FSGQLParser::reference() {
  ReferenceContext *_localctx = _tracker.createInstance<ReferenceContext>(_ctx, getState());
  enterRule(_localctx, 60, FSGQLParser::RuleReference);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(347);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::FROM:
      case FSGQLParser::TOP:
      case FSGQLParser::BOTTOM:
      case FSGQLParser::MIDDLE:
      case FSGQLParser::LAST:
      case FSGQLParser::FIRST:
      case FSGQLParser::LEFTMOST:
      case FSGQLParser::RIGHTMOST:
      case FSGQLParser::COLUMN:
      case FSGQLParser::ROW:
      case FSGQLParser::REMOTE:
      case FSGQLParser::PART:
      case FSGQLParser::CONFIRMED:
      case FSGQLParser::PROVISIONAL:
      case FSGQLParser::ANY:
      case FSGQLParser::ORDER:
      case FSGQLParser::BY:
      case FSGQLParser::ASC:
      case FSGQLParser::DESC:
      case FSGQLParser::ALL:
      case FSGQLParser::SCENES:
      case FSGQLParser::EQ:
      case FSGQLParser::STAR:
      case FSGQLParser::STRING:
      case FSGQLParser::NODEREF:
      case FSGQLParser::ID: {
        enterOuterAlt(_localctx, 1);
        setState(342);
        term();
        break;
      }

      case FSGQLParser::LPAREN: {
        enterOuterAlt(_localctx, 2);
        setState(343);
        match(FSGQLParser::LPAREN);
        setState(344);
        chain();
        setState(345);
        match(FSGQLParser::RPAREN);
        break;
      }

    default:
      throw NoViableAltException(this);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- SoftKeywordContext ------------------------------------------------------------------

FSGQLParser::SoftKeywordContext::SoftKeywordContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::TOP() {
  return getToken(FSGQLParser::TOP, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::BOTTOM() {
  return getToken(FSGQLParser::BOTTOM, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::MIDDLE() {
  return getToken(FSGQLParser::MIDDLE, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::LAST() {
  return getToken(FSGQLParser::LAST, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::FIRST() {
  return getToken(FSGQLParser::FIRST, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::COLUMN() {
  return getToken(FSGQLParser::COLUMN, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::ROW() {
  return getToken(FSGQLParser::ROW, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::LEFTMOST() {
  return getToken(FSGQLParser::LEFTMOST, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::RIGHTMOST() {
  return getToken(FSGQLParser::RIGHTMOST, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::FROM() {
  return getToken(FSGQLParser::FROM, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::REMOTE() {
  return getToken(FSGQLParser::REMOTE, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::PART() {
  return getToken(FSGQLParser::PART, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::CONFIRMED() {
  return getToken(FSGQLParser::CONFIRMED, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::PROVISIONAL() {
  return getToken(FSGQLParser::PROVISIONAL, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::ANY() {
  return getToken(FSGQLParser::ANY, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::ORDER() {
  return getToken(FSGQLParser::ORDER, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::BY() {
  return getToken(FSGQLParser::BY, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::ASC() {
  return getToken(FSGQLParser::ASC, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::DESC() {
  return getToken(FSGQLParser::DESC, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::ALL() {
  return getToken(FSGQLParser::ALL, 0);
}

tree::TerminalNode* FSGQLParser::SoftKeywordContext::SCENES() {
  return getToken(FSGQLParser::SCENES, 0);
}


size_t FSGQLParser::SoftKeywordContext::getRuleIndex() const {
  return FSGQLParser::RuleSoftKeyword;
}

antlrcpp::Any FSGQLParser::SoftKeywordContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitSoftKeyword(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::SoftKeywordContext* FSGQLParser::softKeyword() {
  SoftKeywordContext *_localctx = _tracker.createInstance<SoftKeywordContext>(_ctx, getState());
  enterRule(_localctx, 62, FSGQLParser::RuleSoftKeyword);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(349);
    _la = _input->LA(1);
    if (!((((_la & ~ 0x3fULL) == 0) &&
      ((1ULL << _la) & ((1ULL << FSGQLParser::FROM)
      | (1ULL << FSGQLParser::TOP)
      | (1ULL << FSGQLParser::BOTTOM)
      | (1ULL << FSGQLParser::MIDDLE)
      | (1ULL << FSGQLParser::LAST)
      | (1ULL << FSGQLParser::FIRST)
      | (1ULL << FSGQLParser::LEFTMOST)
      | (1ULL << FSGQLParser::RIGHTMOST)
      | (1ULL << FSGQLParser::COLUMN)
      | (1ULL << FSGQLParser::ROW)
      | (1ULL << FSGQLParser::REMOTE)
      | (1ULL << FSGQLParser::PART)
      | (1ULL << FSGQLParser::CONFIRMED)
      | (1ULL << FSGQLParser::PROVISIONAL)
      | (1ULL << FSGQLParser::ANY)
      | (1ULL << FSGQLParser::ORDER)
      | (1ULL << FSGQLParser::BY)
      | (1ULL << FSGQLParser::ASC)
      | (1ULL << FSGQLParser::DESC)
      | (1ULL << FSGQLParser::ALL)
      | (1ULL << FSGQLParser::SCENES))) != 0))) {
    _errHandler->recoverInline(this);
    }
    else {
      _errHandler->reportMatch(this);
      consume();
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

//----------------- AnyWordContext ------------------------------------------------------------------

FSGQLParser::AnyWordContext::AnyWordContext(ParserRuleContext *parent, size_t invokingState)
  : ParserRuleContext(parent, invokingState) {
}

tree::TerminalNode* FSGQLParser::AnyWordContext::ID() {
  return getToken(FSGQLParser::ID, 0);
}

FSGQLParser::SoftKeywordContext* FSGQLParser::AnyWordContext::softKeyword() {
  return getRuleContext<FSGQLParser::SoftKeywordContext>(0);
}


size_t FSGQLParser::AnyWordContext::getRuleIndex() const {
  return FSGQLParser::RuleAnyWord;
}

antlrcpp::Any FSGQLParser::AnyWordContext::accept(tree::ParseTreeVisitor *visitor) {
  if (auto parserVisitor = dynamic_cast<FSGQLVisitor*>(visitor))
    return parserVisitor->visitAnyWord(this);
  else
    return visitor->visitChildren(this);
}

FSGQLParser::AnyWordContext* FSGQLParser::anyWord() {
  AnyWordContext *_localctx = _tracker.createInstance<AnyWordContext>(_ctx, getState());
  enterRule(_localctx, 64, FSGQLParser::RuleAnyWord);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(353);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::ID: {
        enterOuterAlt(_localctx, 1);
        setState(351);
        match(FSGQLParser::ID);
        break;
      }

      case FSGQLParser::FROM:
      case FSGQLParser::TOP:
      case FSGQLParser::BOTTOM:
      case FSGQLParser::MIDDLE:
      case FSGQLParser::LAST:
      case FSGQLParser::FIRST:
      case FSGQLParser::LEFTMOST:
      case FSGQLParser::RIGHTMOST:
      case FSGQLParser::COLUMN:
      case FSGQLParser::ROW:
      case FSGQLParser::REMOTE:
      case FSGQLParser::PART:
      case FSGQLParser::CONFIRMED:
      case FSGQLParser::PROVISIONAL:
      case FSGQLParser::ANY:
      case FSGQLParser::ORDER:
      case FSGQLParser::BY:
      case FSGQLParser::ASC:
      case FSGQLParser::DESC:
      case FSGQLParser::ALL:
      case FSGQLParser::SCENES: {
        enterOuterAlt(_localctx, 2);
        setState(352);
        softKeyword();
        break;
      }

    default:
      throw NoViableAltException(this);
    }
   
  }
  catch (RecognitionException &e) {
    _errHandler->reportError(this, e);
    _localctx->exception = std::current_exception();
    _errHandler->recover(this, _localctx->exception);
  }

  return _localctx;
}

// Static vars and initialization.
std::vector<dfa::DFA> FSGQLParser::_decisionToDFA;
atn::PredictionContextCache FSGQLParser::_sharedContextCache;

// We own the ATN which in turn owns the ATN states.
atn::ATN FSGQLParser::_atn;
std::vector<uint16_t> FSGQLParser::_serializedATN;

std::vector<std::string> FSGQLParser::_ruleNames = {
  "query", "statement", "answer", "sceneClause", "orderClause", "orderKey", 
  "nodeRef", "chain", "link", "arrow", "edgeFilter", "edgeCond", "chainTerm", 
  "term", "pattern", "labelWord", "attrFilter", "attrCond", "cmpOp", "signedNumber", 
  "selector", "selectorBody", "index", "predicates", "predOr", "predAnd", 
  "predNot", "predicate", "spatialOp", "distance", "reference", "softKeyword", 
  "anyWord"
};

std::vector<std::string> FSGQLParser::_literalNames = {
  "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", 
  "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", 
  "", "", "", "", "", "", "", "", "", "", "", "", "'<='", "'>='", "'!='", 
  "'=='", "'<'", "'>'", "'='", "'-'", "'*'", "':'", "','", "';'", "'['", 
  "']'", "'{'", "'}'", "'('", "')'"
};

std::vector<std::string> FSGQLParser::_symbolicNames = {
  "", "FIND", "COUNT", "EXPLAIN", "SHOW", "PATH", "IN", "SCENE", "OF", "NEAR", 
  "NEXT", "TO", "ON", "INSIDE", "ABOVE", "BELOW", "LEFT", "RIGHT", "NEAREST", 
  "FARTHEST", "FROM", "AND", "OR", "NOT", "TOP", "BOTTOM", "MIDDLE", "LAST", 
  "FIRST", "LEFTMOST", "RIGHTMOST", "COLUMN", "ROW", "REMOTE", "PART", "CONFIRMED", 
  "PROVISIONAL", "ANY", "ORDER", "BY", "ASC", "DESC", "ALL", "SCENES", "LLARROW", 
  "LARROW", "RRARROW", "RARROW", "LE", "GE", "NE", "EQEQ", "LT", "GT", "EQ", 
  "MINUS", "STAR", "COLON", "COMMA", "SEMI", "LBRACK", "RBRACK", "LBRACE", 
  "RBRACE", "LPAREN", "RPAREN", "ORDINAL", "FLOAT", "INT", "STRING", "NODEREF", 
  "ID", "WS"
};

dfa::Vocabulary FSGQLParser::_vocabulary(_literalNames, _symbolicNames);

std::vector<std::string> FSGQLParser::_tokenNames;

FSGQLParser::Initializer::Initializer() {
	for (size_t i = 0; i < _symbolicNames.size(); ++i) {
		std::string name = _vocabulary.getLiteralName(i);
		if (name.empty()) {
			name = _vocabulary.getSymbolicName(i);
		}

		if (name.empty()) {
			_tokenNames.push_back("<INVALID>");
		} else {
      _tokenNames.push_back(name);
    }
	}

  _serializedATN = {
    0x3, 0x608b, 0xa72a, 0x8133, 0xb9ed, 0x417c, 0x3be7, 0x7786, 0x5964, 
    0x3, 0x4a, 0x166, 0x4, 0x2, 0x9, 0x2, 0x4, 0x3, 0x9, 0x3, 0x4, 0x4, 
    0x9, 0x4, 0x4, 0x5, 0x9, 0x5, 0x4, 0x6, 0x9, 0x6, 0x4, 0x7, 0x9, 0x7, 
    0x4, 0x8, 0x9, 0x8, 0x4, 0x9, 0x9, 0x9, 0x4, 0xa, 0x9, 0xa, 0x4, 0xb, 
    0x9, 0xb, 0x4, 0xc, 0x9, 0xc, 0x4, 0xd, 0x9, 0xd, 0x4, 0xe, 0x9, 0xe, 
    0x4, 0xf, 0x9, 0xf, 0x4, 0x10, 0x9, 0x10, 0x4, 0x11, 0x9, 0x11, 0x4, 
    0x12, 0x9, 0x12, 0x4, 0x13, 0x9, 0x13, 0x4, 0x14, 0x9, 0x14, 0x4, 0x15, 
    0x9, 0x15, 0x4, 0x16, 0x9, 0x16, 0x4, 0x17, 0x9, 0x17, 0x4, 0x18, 0x9, 
    0x18, 0x4, 0x19, 0x9, 0x19, 0x4, 0x1a, 0x9, 0x1a, 0x4, 0x1b, 0x9, 0x1b, 
    0x4, 0x1c, 0x9, 0x1c, 0x4, 0x1d, 0x9, 0x1d, 0x4, 0x1e, 0x9, 0x1e, 0x4, 
    0x1f, 0x9, 0x1f, 0x4, 0x20, 0x9, 0x20, 0x4, 0x21, 0x9, 0x21, 0x4, 0x22, 
    0x9, 0x22, 0x3, 0x2, 0x3, 0x2, 0x5, 0x2, 0x47, 0xa, 0x2, 0x3, 0x2, 0x3, 
    0x2, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x4f, 0xa, 0x3, 
    0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x53, 0xa, 0x3, 0x3, 0x3, 0x5, 0x3, 0x56, 
    0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x5c, 0xa, 
    0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x60, 0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 
    0x5, 0x3, 0x64, 0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x69, 
    0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x6d, 0xa, 0x3, 0x3, 0x3, 0x5, 
    0x3, 0x70, 0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x75, 0xa, 
    0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x7a, 0xa, 0x3, 0x3, 0x3, 
    0x3, 0x3, 0x5, 0x3, 0x7e, 0xa, 0x3, 0x3, 0x3, 0x5, 0x3, 0x81, 0xa, 0x3, 
    0x5, 0x3, 0x83, 0xa, 0x3, 0x3, 0x4, 0x3, 0x4, 0x5, 0x4, 0x87, 0xa, 0x4, 
    0x3, 0x4, 0x3, 0x4, 0x3, 0x5, 0x3, 0x5, 0x3, 0x5, 0x3, 0x5, 0x3, 0x5, 
    0x3, 0x5, 0x5, 0x5, 0x91, 0xa, 0x5, 0x3, 0x6, 0x3, 0x6, 0x3, 0x6, 0x3, 
    0x6, 0x3, 0x6, 0x7, 0x6, 0x98, 0xa, 0x6, 0xc, 0x6, 0xe, 0x6, 0x9b, 0xb, 
    0x6, 0x3, 0x7, 0x3, 0x7, 0x3, 0x7, 0x5, 0x7, 0xa0, 0xa, 0x7, 0x3, 0x7, 
    0x3, 0x7, 0x5, 0x7, 0xa4, 0xa, 0x7, 0x5, 0x7, 0xa6, 0xa, 0x7, 0x3, 0x8, 
    0x3, 0x8, 0x3, 0x9, 0x3, 0x9, 0x3, 0x9, 0x3, 0x9, 0x7, 0x9, 0xae, 0xa, 
    0x9, 0xc, 0x9, 0xe, 0x9, 0xb1, 0xb, 0x9, 0x3, 0xa, 0x3, 0xa, 0x5, 0xa, 
    0xb5, 0xa, 0xa, 0x3, 0xb, 0x3, 0xb, 0x3, 0xc, 0x3, 0xc, 0x3, 0xc, 0x3, 
    0xc, 0x7, 0xc, 0xbd, 0xa, 0xc, 0xc, 0xc, 0xe, 0xc, 0xc0, 0xb, 0xc, 0x3, 
    0xc, 0x3, 0xc, 0x3, 0xd, 0x3, 0xd, 0x3, 0xd, 0x3, 0xd, 0x5, 0xd, 0xc8, 
    0xa, 0xd, 0x3, 0xe, 0x3, 0xe, 0x5, 0xe, 0xcc, 0xa, 0xe, 0x3, 0xf, 0x3, 
    0xf, 0x5, 0xf, 0xd0, 0xa, 0xf, 0x3, 0xf, 0x3, 0xf, 0x3, 0xf, 0x7, 0xf, 
    0xd5, 0xa, 0xf, 0xc, 0xf, 0xe, 0xf, 0xd8, 0xb, 0xf, 0x3, 0x10, 0x3, 
    0x10, 0x3, 0x10, 0x3, 0x10, 0x5, 0x10, 0xde, 0xa, 0x10, 0x3, 0x10, 0x3, 
    0x10, 0x3, 0x10, 0x5, 0x10, 0xe3, 0xa, 0x10, 0x3, 0x11, 0x3, 0x11, 0x5, 
    0x11, 0xe7, 0xa, 0x11, 0x3, 0x12, 0x3, 0x12, 0x3, 0x12, 0x3, 0x12, 0x7, 
    0x12, 0xed, 0xa, 0x12, 0xc, 0x12, 0xe, 0x12, 0xf0, 0xb, 0x12, 0x3, 0x12, 
    0x3, 0x12, 0x3, 0x13, 0x3, 0x13, 0x3, 0x13, 0x3, 0x13, 0x3, 0x14, 0x3, 
    0x14, 0x3, 0x15, 0x5, 0x15, 0xfb, 0xa, 0x15, 0x3, 0x15, 0x3, 0x15, 0x3, 
    0x16, 0x3, 0x16, 0x3, 0x16, 0x3, 0x16, 0x3, 0x17, 0x3, 0x17, 0x3, 0x17, 
    0x3, 0x17, 0x3, 0x17, 0x3, 0x17, 0x3, 0x17, 0x3, 0x17, 0x3, 0x17, 0x3, 
    0x17, 0x3, 0x17, 0x3, 0x17, 0x3, 0x17, 0x3, 0x17, 0x3, 0x17, 0x3, 0x17, 
    0x5, 0x17, 0x113, 0xa, 0x17, 0x3, 0x18, 0x5, 0x18, 0x116, 0xa, 0x18, 
    0x3, 0x18, 0x3, 0x18, 0x3, 0x18, 0x5, 0x18, 0x11b, 0xa, 0x18, 0x3, 0x19, 
    0x3, 0x19, 0x3, 0x1a, 0x3, 0x1a, 0x3, 0x1a, 0x7, 0x1a, 0x122, 0xa, 0x1a, 
    0xc, 0x1a, 0xe, 0x1a, 0x125, 0xb, 0x1a, 0x3, 0x1b, 0x3, 0x1b, 0x3, 0x1b, 
    0x7, 0x1b, 0x12a, 0xa, 0x1b, 0xc, 0x1b, 0xe, 0x1b, 0x12d, 0xb, 0x1b, 
    0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 
    0x1c, 0x5, 0x1c, 0x136, 0xa, 0x1c, 0x3, 0x1d, 0x3, 0x1d, 0x5, 0x1d, 
    0x13a, 0xa, 0x1d, 0x3, 0x1d, 0x3, 0x1d, 0x3, 0x1e, 0x3, 0x1e, 0x3, 0x1e, 
    0x3, 0x1e, 0x3, 0x1e, 0x3, 0x1e, 0x3, 0x1e, 0x3, 0x1e, 0x3, 0x1e, 0x3, 
    0x1e, 0x3, 0x1e, 0x3, 0x1e, 0x3, 0x1e, 0x3, 0x1e, 0x5, 0x1e, 0x14c, 
    0xa, 0x1e, 0x3, 0x1e, 0x3, 0x1e, 0x5, 0x1e, 0x150, 0xa, 0x1e, 0x3, 0x1f, 
    0x3, 0x1f, 0x3, 0x1f, 0x5, 0x1f, 0x155, 0xa, 0x1f, 0x3, 0x1f, 0x3, 0x1f, 
    0x3, 0x20, 0x3, 0x20, 0x3, 0x20, 0x3, 0x20, 0x3, 0x20, 0x5, 0x20, 0x15e, 
    0xa, 0x20, 0x3, 0x21, 0x3, 0x21, 0x3, 0x22, 0x3, 0x22, 0x5, 0x22, 0x164, 
    0xa, 0x22, 0x3, 0x22, 0x2, 0x2, 0x23, 0x2, 0x4, 0x6, 0x8, 0xa, 0xc, 
    0xe, 0x10, 0x12, 0x14, 0x16, 0x18, 0x1a, 0x1c, 0x1e, 0x20, 0x22, 0x24, 
    0x26, 0x28, 0x2a, 0x2c, 0x2e, 0x30, 0x32, 0x34, 0x36, 0x38, 0x3a, 0x3c, 
    0x3e, 0x40, 0x42, 0x2, 0x11, 0x3, 0x2, 0x3, 0x4, 0x4, 0x2, 0x46, 0x47, 
    0x49, 0x49, 0x4, 0x2, 0x12, 0x13, 0x1a, 0x1b, 0x3, 0x2, 0x2a, 0x2b, 
    0x3, 0x2, 0x46, 0x48, 0x3, 0x2, 0x2e, 0x31, 0x4, 0x2, 0x17, 0x17, 0x3c, 
    0x3c, 0x3, 0x2, 0x32, 0x38, 0x3, 0x2, 0x45, 0x46, 0x4, 0x2, 0x1a, 0x1c, 
    0x1e, 0x20, 0x3, 0x2, 0x1a, 0x1b, 0x3, 0x2, 0x12, 0x13, 0x4, 0x2, 0x12, 
    0x13, 0x1c, 0x1c, 0x3, 0x2, 0x1a, 0x1c, 0x4, 0x2, 0x16, 0x16, 0x1a, 
    0x2d, 0x2, 0x18a, 0x2, 0x44, 0x3, 0x2, 0x2, 0x2, 0x4, 0x82, 0x3, 0x2, 
    0x2, 0x2, 0x6, 0x86, 0x3, 0x2, 0x2, 0x2, 0x8, 0x90, 0x3, 0x2, 0x2, 0x2, 
    0xa, 0x92, 0x3, 0x2, 0x2, 0x2, 0xc, 0xa5, 0x3, 0x2, 0x2, 0x2, 0xe, 0xa7, 
    0x3, 0x2, 0x2, 0x2, 0x10, 0xa9, 0x3, 0x2, 0x2, 0x2, 0x12, 0xb2, 0x3, 
    0x2, 0x2, 0x2, 0x14, 0xb6, 0x3, 0x2, 0x2, 0x2, 0x16, 0xb8, 0x3, 0x2, 
    0x2, 0x2, 0x18, 0xc3, 0x3, 0x2, 0x2, 0x2, 0x1a, 0xc9, 0x3, 0x2, 0x2, 
    0x2, 0x1c, 0xcf, 0x3, 0x2, 0x2, 0x2, 0x1e, 0xe2, 0x3, 0x2, 0x2, 0x2, 
    0x20, 0xe6, 0x3, 0x2, 0x2, 0x2, 0x22, 0xe8, 0x3, 0x2, 0x2, 0x2, 0x24, 
    0xf3, 0x3, 0x2, 0x2, 0x2, 0x26, 0xf7, 0x3, 0x2, 0x2, 0x2, 0x28, 0xfa, 
    0x3, 0x2, 0x2, 0x2, 0x2a, 0xfe, 0x3, 0x2, 0x2, 0x2, 0x2c, 0x112, 0x3, 
    0x2, 0x2, 0x2, 0x2e, 0x11a, 0x3, 0x2, 0x2, 0x2, 0x30, 0x11c, 0x3, 0x2, 
    0x2, 0x2, 0x32, 0x11e, 0x3, 0x2, 0x2, 0x2, 0x34, 0x126, 0x3, 0x2, 0x2, 
    0x2, 0x36, 0x135, 0x3, 0x2, 0x2, 0x2, 0x38, 0x137, 0x3, 0x2, 0x2, 0x2, 
    0x3a, 0x14f, 0x3, 0x2, 0x2, 0x2, 0x3c, 0x151, 0x3, 0x2, 0x2, 0x2, 0x3e, 
    0x15d, 0x3, 0x2, 0x2, 0x2, 0x40, 0x15f, 0x3, 0x2, 0x2, 0x2, 0x42, 0x163, 
    0x3, 0x2, 0x2, 0x2, 0x44, 0x46, 0x5, 0x4, 0x3, 0x2, 0x45, 0x47, 0x7, 
    0x3d, 0x2, 0x2, 0x46, 0x45, 0x3, 0x2, 0x2, 0x2, 0x46, 0x47, 0x3, 0x2, 
    0x2, 0x2, 0x47, 0x48, 0x3, 0x2, 0x2, 0x2, 0x48, 0x49, 0x7, 0x2, 0x2, 
    0x3, 0x49, 0x3, 0x3, 0x2, 0x2, 0x2, 0x4a, 0x4e, 0x7, 0x3, 0x2, 0x2, 
    0x4b, 0x4c, 0x5, 0x6, 0x4, 0x2, 0x4c, 0x4d, 0x7, 0xa, 0x2, 0x2, 0x4d, 
    0x4f, 0x3, 0x2, 0x2, 0x2, 0x4e, 0x4b, 0x3, 0x2, 0x2, 0x2, 0x4e, 0x4f, 
    0x3, 0x2, 0x2, 0x2, 0x4f, 0x50, 0x3, 0x2, 0x2, 0x2, 0x50, 0x52, 0x5, 
    0x10, 0x9, 0x2, 0x51, 0x53, 0x5, 0xa, 0x6, 0x2, 0x52, 0x51, 0x3, 0x2, 
    0x2, 0x2, 0x52, 0x53, 0x3, 0x2, 0x2, 0x2, 0x53, 0x55, 0x3, 0x2, 0x2, 
    0x2, 0x54, 0x56, 0x5, 0x8, 0x5, 0x2, 0x55, 0x54, 0x3, 0x2, 0x2, 0x2, 
    0x55, 0x56, 0x3, 0x2, 0x2, 0x2, 0x56, 0x83, 0x3, 0x2, 0x2, 0x2, 0x57, 
    0x5b, 0x7, 0x4, 0x2, 0x2, 0x58, 0x59, 0x5, 0x6, 0x4, 0x2, 0x59, 0x5a, 
    0x7, 0xa, 0x2, 0x2, 0x5a, 0x5c, 0x3, 0x2, 0x2, 0x2, 0x5b, 0x58, 0x3, 
    0x2, 0x2, 0x2, 0x5b, 0x5c, 0x3, 0x2, 0x2, 0x2, 0x5c, 0x5d, 0x3, 0x2, 
    0x2, 0x2, 0x5d, 0x5f, 0x5, 0x10, 0x9, 0x2, 0x5e, 0x60, 0x5, 0x8, 0x5, 
    0x2, 0x5f, 0x5e, 0x3, 0x2, 0x2, 0x2, 0x5f, 0x60, 0x3, 0x2, 0x2, 0x2, 
    0x60, 0x83, 0x3, 0x2, 0x2, 0x2, 0x61, 0x63, 0x7, 0x5, 0x2, 0x2, 0x62, 
    0x64, 0x9, 0x2, 0x2, 0x2, 0x63, 0x62, 0x3, 0x2, 0x2, 0x2, 0x63, 0x64, 
    0x3, 0x2, 0x2, 0x2, 0x64, 0x68, 0x3, 0x2, 0x2, 0x2, 0x65, 0x66, 0x5, 
    0x6, 0x4, 0x2, 0x66, 0x67, 0x7, 0xa, 0x2, 0x2, 0x67, 0x69, 0x3, 0x2, 
    0x2, 0x2, 0x68, 0x65, 0x3, 0x2, 0x2, 0x2, 0x68, 0x69, 0x3, 0x2, 0x2, 
    0x2, 0x69, 0x6a, 0x3, 0x2, 0x2, 0x2, 0x6a, 0x6c, 0x5, 0x10, 0x9, 0x2, 
    0x6b, 0x6d, 0x5, 0xa, 0x6, 0x2, 0x6c, 0x6b, 0x3, 0x2, 0x2, 0x2, 0x6c, 
    0x6d, 0x3, 0x2, 0x2, 0x2, 0x6d, 0x6f, 0x3, 0x2, 0x2, 0x2, 0x6e, 0x70, 
    0x5, 0x8, 0x5, 0x2, 0x6f, 0x6e, 0x3, 0x2, 0x2, 0x2, 0x6f, 0x70, 0x3, 
    0x2, 0x2, 0x2, 0x70, 0x83, 0x3, 0x2, 0x2, 0x2, 0x71, 0x72, 0x7, 0x6, 
    0x2, 0x2, 0x72, 0x74, 0x5, 0xe, 0x8, 0x2, 0x73, 0x75, 0x5, 0x8, 0x5, 
    0x2, 0x74, 0x73, 0x3, 0x2, 0x2, 0x2, 0x74, 0x75, 0x3, 0x2, 0x2, 0x2, 
    0x75, 0x83, 0x3, 0x2, 0x2, 0x2, 0x76, 0x77, 0x7, 0x7, 0x2, 0x2, 0x77, 
    0x79, 0x5, 0xe, 0x8, 0x2, 0x78, 0x7a, 0x5, 0x8, 0x5, 0x2, 0x79, 0x78, 
    0x3, 0x2, 0x2, 0x2, 0x79, 0x7a, 0x3, 0x2, 0x2, 0x2, 0x7a, 0x83, 0x3, 
    0x2, 0x2, 0x2, 0x7b, 0x7d, 0x5, 0x10, 0x9, 0x2, 0x7c, 0x7e, 0x5, 0xa, 
    0x6, 0x2, 0x7d, 0x7c, 0x3, 0x2, 0x2, 0x2, 0x7d, 0x7e, 0x3, 0x2, 0x2, 
    0x2, 0x7e, 0x80, 0x3, 0x2, 0x2, 0x2, 0x7f, 0x81, 0x5, 0x8, 0x5, 0x2, 
    0x80, 0x7f, 0x3, 0x2, 0x2, 0x2, 0x80, 0x81, 0x3, 0x2, 0x2, 0x2, 0x81, 
    0x83, 0x3, 0x2, 0x2, 0x2, 0x82, 0x4a, 0x3, 0x2, 0x2, 0x2, 0x82, 0x57, 
    0x3, 0x2, 0x2, 0x2, 0x82, 0x61, 0x3, 0x2, 0x2, 0x2, 0x82, 0x71, 0x3, 
    0x2, 0x2, 0x2, 0x82, 0x76, 0x3, 0x2, 0x2, 0x2, 0x82, 0x7b, 0x3, 0x2, 
    0x2, 0x2, 0x83, 0x5, 0x3, 0x2, 0x2, 0x2, 0x84, 0x85, 0x7, 0x49, 0x2, 
    0x2, 0x85, 0x87, 0x7, 0x3b, 0x2, 0x2, 0x86, 0x84, 0x3, 0x2, 0x2, 0x2, 
    0x86, 0x87, 0x3, 0x2, 0x2, 0x2, 0x87, 0x88, 0x3, 0x2, 0x2, 0x2, 0x88, 
    0x89, 0x5, 0x1e, 0x10, 0x2, 0x89, 0x7, 0x3, 0x2, 0x2, 0x2, 0x8a, 0x8b, 
    0x7, 0x8, 0x2, 0x2, 0x8b, 0x8c, 0x7, 0x9, 0x2, 0x2, 0x8c, 0x91, 0x9, 
    0x3, 0x2, 0x2, 0x8d, 0x8e, 0x7, 0x8, 0x2, 0x2, 0x8e, 0x8f, 0x7, 0x2c, 
    0x2, 0x2, 0x8f, 0x91, 0x7, 0x2d, 0x2, 0x2, 0x90, 0x8a, 0x3, 0x2, 0x2, 
    0x2, 0x90, 0x8d, 0x3, 0x2, 0x2, 0x2, 0x91, 0x9, 0x3, 0x2, 0x2, 0x2, 
    0x92, 0x93, 0x7, 0x28, 0x2, 0x2, 0x93, 0x94, 0x7, 0x29, 0x2, 0x2, 0x94, 
    0x99, 0x5, 0xc, 0x7, 0x2, 0x95, 0x96, 0x7, 0x3c, 0x2, 0x2, 0x96, 0x98, 
    0x5, 0xc, 0x7, 0x2, 0x97, 0x95, 0x3, 0x2, 0x2, 0x2, 0x98, 0x9b, 0x3, 
    0x2, 0x2, 0x2, 0x99, 0x97, 0x3, 0x2, 0x2, 0x2, 0x99, 0x9a, 0x3, 0x2, 
    0x2, 0x2, 0x9a, 0xb, 0x3, 0x2, 0x2, 0x2, 0x9b, 0x99, 0x3, 0x2, 0x2, 
    0x2, 0x9c, 0x9f, 0x9, 0x4, 0x2, 0x2, 0x9d, 0x9e, 0x7, 0xd, 0x2, 0x2, 
    0x9e, 0xa0, 0x9, 0x4, 0x2, 0x2, 0x9f, 0x9d, 0x3, 0x2, 0x2, 0x2, 0x9f, 
    0xa0, 0x3, 0x2, 0x2, 0x2, 0xa0, 0xa6, 0x3, 0x2, 0x2, 0x2, 0xa1, 0xa3, 
    0x5, 0x42, 0x22, 0x2, 0xa2, 0xa4, 0x9, 0x5, 0x2, 0x2, 0xa3, 0xa2, 0x3, 
    0x2, 0x2, 0x2, 0xa3, 0xa4, 0x3, 0x2, 0x2, 0x2, 0xa4, 0xa6, 0x3, 0x2, 
    0x2, 0x2, 0xa5, 0x9c, 0x3, 0x2, 0x2, 0x2, 0xa5, 0xa1, 0x3, 0x2, 0x2, 
    0x2, 0xa6, 0xd, 0x3, 0x2, 0x2, 0x2, 0xa7, 0xa8, 0x9, 0x6, 0x2, 0x2, 
    0xa8, 0xf, 0x3, 0x2, 0x2, 0x2, 0xa9, 0xaf, 0x5, 0x1a, 0xe, 0x2, 0xaa, 
    0xab, 0x5, 0x12, 0xa, 0x2, 0xab, 0xac, 0x5, 0x1a, 0xe, 0x2, 0xac, 0xae, 
    0x3, 0x2, 0x2, 0x2, 0xad, 0xaa, 0x3, 0x2, 0x2, 0x2, 0xae, 0xb1, 0x3, 
    0x2, 0x2, 0x2, 0xaf, 0xad, 0x3, 0x2, 0x2, 0x2, 0xaf, 0xb0, 0x3, 0x2, 
    0x2, 0x2, 0xb0, 0x11, 0x3, 0x2, 0x2, 0x2, 0xb1, 0xaf, 0x3, 0x2, 0x2, 
    0x2, 0xb2, 0xb4, 0x5, 0x14, 0xb, 0x2, 0xb3, 0xb5, 0x5, 0x16, 0xc, 0x2, 
    0xb4, 0xb3, 0x3, 0x2, 0x2, 0x2, 0xb4, 0xb5, 0x3, 0x2, 0x2, 0x2, 0xb5, 
    0x13, 0x3, 0x2, 0x2, 0x2, 0xb6, 0xb7, 0x9, 0x7, 0x2, 0x2, 0xb7, 0x15, 
    0x3, 0x2, 0x2, 0x2, 0xb8, 0xb9, 0x7, 0x3e, 0x2, 0x2, 0xb9, 0xbe, 0x5, 
    0x18, 0xd, 0x2, 0xba, 0xbb, 0x7, 0x3c, 0x2, 0x2, 0xbb, 0xbd, 0x5, 0x18, 
    0xd, 0x2, 0xbc, 0xba, 0x3, 0x2, 0x2, 0x2, 0xbd, 0xc0, 0x3, 0x2, 0x2, 
    0x2, 0xbe, 0xbc, 0x3, 0x2, 0x2, 0x2, 0xbe, 0xbf, 0x3, 0x2, 0x2, 0x2, 
    0xbf, 0xc1, 0x3, 0x2, 0x2, 0x2, 0xc0, 0xbe, 0x3, 0x2, 0x2, 0x2, 0xc1, 
    0xc2, 0x7, 0x3f, 0x2, 0x2, 0xc2, 0x17, 0x3, 0x2, 0x2, 0x2, 0xc3, 0xc7, 
    0x5, 0x42, 0x22, 0x2, 0xc4, 0xc5, 0x5, 0x26, 0x14, 0x2, 0xc5, 0xc6, 
    0x5, 0x28, 0x15, 0x2, 0xc6, 0xc8, 0x3, 0x2, 0x2, 0x2, 0xc7, 0xc4, 0x3, 
    0x2, 0x2, 0x2, 0xc7, 0xc8, 0x3, 0x2, 0x2, 0x2, 0xc8, 0x19, 0x3, 0x2, 
    0x2, 0x2, 0xc9, 0xcb, 0x5, 0x1c, 0xf, 0x2, 0xca, 0xcc, 0x5, 0x30, 0x19, 
    0x2, 0xcb, 0xca, 0x3, 0x2, 0x2, 0x2, 0xcb, 0xcc, 0x3, 0x2, 0x2, 0x2, 
    0xcc, 0x1b, 0x3, 0x2, 0x2, 0x2, 0xcd, 0xce, 0x7, 0x49, 0x2, 0x2, 0xce, 
    0xd0, 0x7, 0x3b, 0x2, 0x2, 0xcf, 0xcd, 0x3, 0x2, 0x2, 0x2, 0xcf, 0xd0, 
    0x3, 0x2, 0x2, 0x2, 0xd0, 0xd1, 0x3, 0x2, 0x2, 0x2, 0xd1, 0xd6, 0x5, 
    0x1e, 0x10, 0x2, 0xd2, 0xd5, 0x5, 0x22, 0x12, 0x2, 0xd3, 0xd5, 0x5, 
    0x2a, 0x16, 0x2, 0xd4, 0xd2, 0x3, 0x2, 0x2, 0x2, 0xd4, 0xd3, 0x3, 0x2, 
    0x2, 0x2, 0xd5, 0xd8, 0x3, 0x2, 0x2, 0x2, 0xd6, 0xd4, 0x3, 0x2, 0x2, 
    0x2, 0xd6, 0xd7, 0x3, 0x2, 0x2, 0x2, 0xd7, 0x1d, 0x3, 0x2, 0x2, 0x2, 
    0xd8, 0xd6, 0x3, 0x2, 0x2, 0x2, 0xd9, 0xe3, 0x7, 0x3a, 0x2, 0x2, 0xda, 
    0xdd, 0x7, 0x38, 0x2, 0x2, 0xdb, 0xde, 0x7, 0x47, 0x2, 0x2, 0xdc, 0xde, 
    0x5, 0x20, 0x11, 0x2, 0xdd, 0xdb, 0x3, 0x2, 0x2, 0x2, 0xdd, 0xdc, 0x3, 
    0x2, 0x2, 0x2, 0xde, 0xe3, 0x3, 0x2, 0x2, 0x2, 0xdf, 0xe3, 0x7, 0x47, 
    0x2, 0x2, 0xe0, 0xe3, 0x5, 0x20, 0x11, 0x2, 0xe1, 0xe3, 0x7, 0x48, 0x2, 
    0x2, 0xe2, 0xd9, 0x3, 0x2, 0x2, 0x2, 0xe2, 0xda, 0x3, 0x2, 0x2, 0x2, 
    0xe2, 0xdf, 0x3, 0x2, 0x2, 0x2, 0xe2, 0xe0, 0x3, 0x2, 0x2, 0x2, 0xe2, 
    0xe1, 0x3, 0x2, 0x2, 0x2, 0xe3, 0x1f, 0x3, 0x2, 0x2, 0x2, 0xe4, 0xe7, 
    0x7, 0x49, 0x2, 0x2, 0xe5, 0xe7, 0x5, 0x40, 0x21, 0x2, 0xe6, 0xe4, 0x3, 
    0x2, 0x2, 0x2, 0xe6, 0xe5, 0x3, 0x2, 0x2, 0x2, 0xe7, 0x21, 0x3, 0x2, 
    0x2, 0x2, 0xe8, 0xe9, 0x7, 0x40, 0x2, 0x2, 0xe9, 0xee, 0x5, 0x24, 0x13, 
    0x2, 0xea, 0xeb, 0x9, 0x8, 0x2, 0x2, 0xeb, 0xed, 0x5, 0x24, 0x13, 0x2, 
    0xec, 0xea, 0x3, 0x2, 0x2, 0x2, 0xed, 0xf0, 0x3, 0x2, 0x2, 0x2, 0xee, 
    0xec, 0x3, 0x2, 0x2, 0x2, 0xee, 0xef, 0x3, 0x2, 0x2, 0x2, 0xef, 0xf1, 
    0x3, 0x2, 0x2, 0x2, 0xf0, 0xee, 0x3, 0x2, 0x2, 0x2, 0xf1, 0xf2, 0x7, 
    0x41, 0x2, 0x2, 0xf2, 0x23, 0x3, 0x2, 0x2, 0x2, 0xf3, 0xf4, 0x5, 0x42, 
    0x22, 0x2, 0xf4, 0xf5, 0x5, 0x26, 0x14, 0x2, 0xf5, 0xf6, 0x5, 0x28, 
    0x15, 0x2, 0xf6, 0x25, 0x3, 0x2, 0x2, 0x2, 0xf7, 0xf8, 0x9, 0x9, 0x2, 
    0x2, 0xf8, 0x27, 0x3, 0x2, 0x2, 0x2, 0xf9, 0xfb, 0x7, 0x39, 0x2, 0x2, 
    0xfa, 0xf9, 0x3, 0x2, 0x2, 0x2, 0xfa, 0xfb, 0x3, 0x2, 0x2, 0x2, 0xfb, 
    0xfc, 0x3, 0x2, 0x2, 0x2, 0xfc, 0xfd, 0x9, 0xa, 0x2, 0x2, 0xfd, 0x29, 
    0x3, 0x2, 0x2, 0x2, 0xfe, 0xff, 0x7, 0x3e, 0x2, 0x2, 0xff, 0x100, 0x5, 
    0x2c, 0x17, 0x2, 0x100, 0x101, 0x7, 0x3f, 0x2, 0x2, 0x101, 0x2b, 0x3, 
    0x2, 0x2, 0x2, 0x102, 0x113, 0x5, 0x2e, 0x18, 0x2, 0x103, 0x113, 0x9, 
    0xb, 0x2, 0x2, 0x104, 0x105, 0x5, 0x2e, 0x18, 0x2, 0x105, 0x106, 0x7, 
    0x16, 0x2, 0x2, 0x106, 0x107, 0x9, 0x4, 0x2, 0x2, 0x107, 0x113, 0x3, 
    0x2, 0x2, 0x2, 0x108, 0x109, 0x9, 0xc, 0x2, 0x2, 0x109, 0x113, 0x9, 
    0xd, 0x2, 0x2, 0x10a, 0x10b, 0x9, 0xe, 0x2, 0x2, 0x10b, 0x113, 0x7, 
    0x21, 0x2, 0x2, 0x10c, 0x10d, 0x7, 0x21, 0x2, 0x2, 0x10d, 0x113, 0x5, 
    0x2e, 0x18, 0x2, 0x10e, 0x10f, 0x9, 0xf, 0x2, 0x2, 0x10f, 0x113, 0x7, 
    0x22, 0x2, 0x2, 0x110, 0x111, 0x7, 0x22, 0x2, 0x2, 0x111, 0x113, 0x5, 
    0x2e, 0x18, 0x2, 0x112, 0x102, 0x3, 0x2, 0x2, 0x2, 0x112, 0x103, 0x3, 
    0x2, 0x2, 0x2, 0x112, 0x104, 0x3, 0x2, 0x2, 0x2, 0x112, 0x108, 0x3, 
    0x2, 0x2, 0x2, 0x112, 0x10a, 0x3, 0x2, 0x2, 0x2, 0x112, 0x10c, 0x3, 
    0x2, 0x2, 0x2, 0x112, 0x10e, 0x3, 0x2, 0x2, 0x2, 0x112, 0x110, 0x3, 
    0x2, 0x2, 0x2, 0x113, 0x2d, 0x3, 0x2, 0x2, 0x2, 0x114, 0x116, 0x7, 0x39, 
    0x2, 0x2, 0x115, 0x114, 0x3, 0x2, 0x2, 0x2, 0x115, 0x116, 0x3, 0x2, 
    0x2, 0x2, 0x116, 0x117, 0x3, 0x2, 0x2, 0x2, 0x117, 0x11b, 0x7, 0x46, 
    0x2, 0x2, 0x118, 0x11b, 0x7, 0x44, 0x2, 0x2, 0x119, 0x11b, 0x7, 0x1d, 
    0x2, 0x2, 0x11a, 0x115, 0x3, 0x2, 0x2, 0x2, 0x11a, 0x118, 0x3, 0x2, 
    0x2, 0x2, 0x11a, 0x119, 0x3, 0x2, 0x2, 0x2, 0x11b, 0x2f, 0x3, 0x2, 0x2, 
    0x2, 0x11c, 0x11d, 0x5, 0x32, 0x1a, 0x2, 0x11d, 0x31, 0x3, 0x2, 0x2, 
    0x2, 0x11e, 0x123, 0x5, 0x34, 0x1b, 0x2, 0x11f, 0x120, 0x7, 0x18, 0x2, 
    0x2, 0x120, 0x122, 0x5, 0x34, 0x1b, 0x2, 0x121, 0x11f, 0x3, 0x2, 0x2, 
    0x2, 0x122, 0x125, 0x3, 0x2, 0x2, 0x2, 0x123, 0x121, 0x3, 0x2, 0x2, 
    0x2, 0x123, 0x124, 0x3, 0x2, 0x2, 0x2, 0x124, 0x33, 0x3, 0x2, 0x2, 0x2, 
    0x125, 0x123, 0x3, 0x2, 0x2, 0x2, 0x126, 0x12b, 0x5, 0x36, 0x1c, 0x2, 
    0x127, 0x128, 0x7, 0x17, 0x2, 0x2, 0x128, 0x12a, 0x5, 0x36, 0x1c, 0x2, 
    0x129, 0x127, 0x3, 0x2, 0x2, 0x2, 0x12a, 0x12d, 0x3, 0x2, 0x2, 0x2, 
    0x12b, 0x129, 0x3, 0x2, 0x2, 0x2, 0x12b, 0x12c, 0x3, 0x2, 0x2, 0x2, 
    0x12c, 0x35, 0x3, 0x2, 0x2, 0x2, 0x12d, 0x12b, 0x3, 0x2, 0x2, 0x2, 0x12e, 
    0x12f, 0x7, 0x19, 0x2, 0x2, 0x12f, 0x136, 0x5, 0x36, 0x1c, 0x2, 0x130, 
    0x131, 0x7, 0x42, 0x2, 0x2, 0x131, 0x132, 0x5, 0x32, 0x1a, 0x2, 0x132, 
    0x133, 0x7, 0x43, 0x2, 0x2, 0x133, 0x136, 0x3, 0x2, 0x2, 0x2, 0x134, 
    0x136, 0x5, 0x38, 0x1d, 0x2, 0x135, 0x12e, 0x3, 0x2, 0x2, 0x2, 0x135, 
    0x130, 0x3, 0x2, 0x2, 0x2, 0x135, 0x134, 0x3, 0x2, 0x2, 0x2, 0x136, 
    0x37, 0x3, 0x2, 0x2, 0x2, 0x137, 0x139, 0x5, 0x3a, 0x1e, 0x2, 0x138, 
    0x13a, 0x5, 0x3c, 0x1f, 0x2, 0x139, 0x138, 0x3, 0x2, 0x2, 0x2, 0x139, 
    0x13a, 0x3, 0x2, 0x2, 0x2, 0x13a, 0x13b, 0x3, 0x2, 0x2, 0x2, 0x13b, 
    0x13c, 0x5, 0x3e, 0x20, 0x2, 0x13c, 0x39, 0x3, 0x2, 0x2, 0x2, 0x13d, 
    0x150, 0x7, 0xb, 0x2, 0x2, 0x13e, 0x13f, 0x7, 0xc, 0x2, 0x2, 0x13f, 
    0x150, 0x7, 0xd, 0x2, 0x2, 0x140, 0x150, 0x7, 0xe, 0x2, 0x2, 0x141, 
    0x150, 0x7, 0x8, 0x2, 0x2, 0x142, 0x150, 0x7, 0xf, 0x2, 0x2, 0x143, 
    0x150, 0x7, 0x10, 0x2, 0x2, 0x144, 0x150, 0x7, 0x11, 0x2, 0x2, 0x145, 
    0x146, 0x7, 0x12, 0x2, 0x2, 0x146, 0x150, 0x7, 0xa, 0x2, 0x2, 0x147, 
    0x148, 0x7, 0x13, 0x2, 0x2, 0x148, 0x150, 0x7, 0xa, 0x2, 0x2, 0x149, 
    0x14b, 0x7, 0x14, 0x2, 0x2, 0x14a, 0x14c, 0x7, 0xd, 0x2, 0x2, 0x14b, 
    0x14a, 0x3, 0x2, 0x2, 0x2, 0x14b, 0x14c, 0x3, 0x2, 0x2, 0x2, 0x14c, 
    0x150, 0x3, 0x2, 0x2, 0x2, 0x14d, 0x14e, 0x7, 0x15, 0x2, 0x2, 0x14e, 
    0x150, 0x7, 0x16, 0x2, 0x2, 0x14f, 0x13d, 0x3, 0x2, 0x2, 0x2, 0x14f, 
    0x13e, 0x3, 0x2, 0x2, 0x2, 0x14f, 0x140, 0x3, 0x2, 0x2, 0x2, 0x14f, 
    0x141, 0x3, 0x2, 0x2, 0x2, 0x14f, 0x142, 0x3, 0x2, 0x2, 0x2, 0x14f, 
    0x143, 0x3, 0x2, 0x2, 0x2, 0x14f, 0x144, 0x3, 0x2, 0x2, 0x2, 0x14f, 
    0x145, 0x3, 0x2, 0x2, 0x2, 0x14f, 0x147, 0x3, 0x2, 0x2, 0x2, 0x14f, 
    0x149, 0x3, 0x2, 0x2, 0x2, 0x14f, 0x14d, 0x3, 0x2, 0x2, 0x2, 0x150, 
    0x3b, 0x3, 0x2, 0x2, 0x2, 0x151, 0x152, 0x7, 0x42, 0x2, 0x2, 0x152, 
    0x154, 0x9, 0xa, 0x2, 0x2, 0x153, 0x155, 0x7, 0x49, 0x2, 0x2, 0x154, 
    0x153, 0x3, 0x2, 0x2, 0x2, 0x154, 0x155, 0x3, 0x2, 0x2, 0x2, 0x155, 
    0x156, 0x3, 0x2, 0x2, 0x2, 0x156, 0x157, 0x7, 0x43, 0x2, 0x2, 0x157, 
    0x3d, 0x3, 0x2, 0x2, 0x2, 0x158, 0x15e, 0x5, 0x1c, 0xf, 0x2, 0x159, 
    0x15a, 0x7, 0x42, 0x2, 0x2, 0x15a, 0x15b, 0x5, 0x10, 0x9, 0x2, 0x15b, 
    0x15c, 0x7, 0x43, 0x2, 0x2, 0x15c, 0x15e, 0x3, 0x2, 0x2, 0x2, 0x15d, 
    0x158, 0x3, 0x2, 0x2, 0x2, 0x15d, 0x159, 0x3, 0x2, 0x2, 0x2, 0x15e, 
    0x3f, 0x3, 0x2, 0x2, 0x2, 0x15f, 0x160, 0x9, 0x10, 0x2, 0x2, 0x160, 
    0x41, 0x3, 0x2, 0x2, 0x2, 0x161, 0x164, 0x7, 0x49, 0x2, 0x2, 0x162, 
    0x164, 0x5, 0x40, 0x21, 0x2, 0x163, 0x161, 0x3, 0x2, 0x2, 0x2, 0x163, 
    0x162, 0x3, 0x2, 0x2, 0x2, 0x164, 0x43, 0x3, 0x2, 0x2, 0x2, 0x30, 0x46, 
    0x4e, 0x52, 0x55, 0x5b, 0x5f, 0x63, 0x68, 0x6c, 0x6f, 0x74, 0x79, 0x7d, 
    0x80, 0x82, 0x86, 0x90, 0x99, 0x9f, 0xa3, 0xa5, 0xaf, 0xb4, 0xbe, 0xc7, 
    0xcb, 0xcf, 0xd4, 0xd6, 0xdd, 0xe2, 0xe6, 0xee, 0xfa, 0x112, 0x115, 
    0x11a, 0x123, 0x12b, 0x135, 0x139, 0x14b, 0x14f, 0x154, 0x15d, 0x163, 
  };

  atn::ATNDeserializer deserializer;
  _atn = deserializer.deserialize(_serializedATN);

  size_t count = _atn.getNumberOfDecisions();
  _decisionToDFA.reserve(count);
  for (size_t i = 0; i < count; i++) { 
    _decisionToDFA.emplace_back(_atn.getDecisionState(i), i);
  }
}

FSGQLParser::Initializer FSGQLParser::_init;
