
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
    setState(62);
    statement();
    setState(64);
    _errHandler->sync(this);

    _la = _input->LA(1);
    if (_la == FSGQLParser::SEMI) {
      setState(63);
      match(FSGQLParser::SEMI);
    }
    setState(66);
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
    setState(115);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::FIND: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::FindStatementContext>(_localctx));
        enterOuterAlt(_localctx, 1);
        setState(68);
        match(FSGQLParser::FIND);
        setState(72);
        _errHandler->sync(this);

        switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 1, _ctx)) {
        case 1: {
          setState(69);
          answer();
          setState(70);
          match(FSGQLParser::OF);
          break;
        }

        }
        setState(74);
        chain();
        setState(76);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(75);
          sceneClause();
        }
        break;
      }

      case FSGQLParser::COUNT: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::CountStatementContext>(_localctx));
        enterOuterAlt(_localctx, 2);
        setState(78);
        match(FSGQLParser::COUNT);
        setState(82);
        _errHandler->sync(this);

        switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 3, _ctx)) {
        case 1: {
          setState(79);
          answer();
          setState(80);
          match(FSGQLParser::OF);
          break;
        }

        }
        setState(84);
        chain();
        setState(86);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(85);
          sceneClause();
        }
        break;
      }

      case FSGQLParser::EXPLAIN: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::ExplainStatementContext>(_localctx));
        enterOuterAlt(_localctx, 3);
        setState(88);
        match(FSGQLParser::EXPLAIN);
        setState(90);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::FIND

        || _la == FSGQLParser::COUNT) {
          setState(89);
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
        setState(95);
        _errHandler->sync(this);

        switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 6, _ctx)) {
        case 1: {
          setState(92);
          answer();
          setState(93);
          match(FSGQLParser::OF);
          break;
        }

        }
        setState(97);
        chain();
        setState(99);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(98);
          sceneClause();
        }
        break;
      }

      case FSGQLParser::SHOW: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::ShowStatementContext>(_localctx));
        enterOuterAlt(_localctx, 4);
        setState(101);
        match(FSGQLParser::SHOW);
        setState(102);
        nodeRef();
        setState(104);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(103);
          sceneClause();
        }
        break;
      }

      case FSGQLParser::PATH: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::PathStatementContext>(_localctx));
        enterOuterAlt(_localctx, 5);
        setState(106);
        match(FSGQLParser::PATH);
        setState(107);
        nodeRef();
        setState(109);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(108);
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
      case FSGQLParser::EQ:
      case FSGQLParser::STAR:
      case FSGQLParser::STRING:
      case FSGQLParser::NODEREF:
      case FSGQLParser::ID: {
        _localctx = dynamic_cast<StatementContext *>(_tracker.createInstance<FSGQLParser::BareStatementContext>(_localctx));
        enterOuterAlt(_localctx, 6);
        setState(111);
        chain();
        setState(113);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::IN) {
          setState(112);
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
    setState(119);
    _errHandler->sync(this);

    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 12, _ctx)) {
    case 1: {
      setState(117);
      dynamic_cast<AnswerContext *>(_localctx)->role = match(FSGQLParser::ID);
      setState(118);
      match(FSGQLParser::COLON);
      break;
    }

    }
    setState(121);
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
    enterOuterAlt(_localctx, 1);
    setState(123);
    match(FSGQLParser::IN);
    setState(124);
    match(FSGQLParser::SCENE);
    setState(125);
    _la = _input->LA(1);
    if (!(((((_la - 62) & ~ 0x3fULL) == 0) &&
      ((1ULL << (_la - 62)) & ((1ULL << (FSGQLParser::INT - 62))
      | (1ULL << (FSGQLParser::STRING - 62))
      | (1ULL << (FSGQLParser::ID - 62)))) != 0))) {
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
  enterRule(_localctx, 8, FSGQLParser::RuleNodeRef);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(127);
    _la = _input->LA(1);
    if (!(((((_la - 62) & ~ 0x3fULL) == 0) &&
      ((1ULL << (_la - 62)) & ((1ULL << (FSGQLParser::INT - 62))
      | (1ULL << (FSGQLParser::STRING - 62))
      | (1ULL << (FSGQLParser::NODEREF - 62)))) != 0))) {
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
  enterRule(_localctx, 10, FSGQLParser::RuleChain);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(129);
    chainTerm();
    setState(135);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while ((((_la & ~ 0x3fULL) == 0) &&
      ((1ULL << _la) & ((1ULL << FSGQLParser::LLARROW)
      | (1ULL << FSGQLParser::LARROW)
      | (1ULL << FSGQLParser::RRARROW)
      | (1ULL << FSGQLParser::RARROW))) != 0)) {
      setState(130);
      link();
      setState(131);
      chainTerm();
      setState(137);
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
  enterRule(_localctx, 12, FSGQLParser::RuleLink);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(138);
    arrow();
    setState(140);
    _errHandler->sync(this);

    _la = _input->LA(1);
    if (_la == FSGQLParser::LBRACK) {
      setState(139);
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
  enterRule(_localctx, 14, FSGQLParser::RuleArrow);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(142);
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
  enterRule(_localctx, 16, FSGQLParser::RuleEdgeFilter);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(144);
    match(FSGQLParser::LBRACK);
    setState(145);
    edgeCond();
    setState(150);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::COMMA) {
      setState(146);
      match(FSGQLParser::COMMA);
      setState(147);
      edgeCond();
      setState(152);
      _errHandler->sync(this);
      _la = _input->LA(1);
    }
    setState(153);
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
  enterRule(_localctx, 18, FSGQLParser::RuleEdgeCond);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(155);
    anyWord();
    setState(159);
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
      setState(156);
      cmpOp();
      setState(157);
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
  enterRule(_localctx, 20, FSGQLParser::RuleChainTerm);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(161);
    term();
    setState(163);
    _errHandler->sync(this);

    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 17, _ctx)) {
    case 1: {
      setState(162);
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
  enterRule(_localctx, 22, FSGQLParser::RuleTerm);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(167);
    _errHandler->sync(this);

    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 18, _ctx)) {
    case 1: {
      setState(165);
      dynamic_cast<TermContext *>(_localctx)->role = match(FSGQLParser::ID);
      setState(166);
      match(FSGQLParser::COLON);
      break;
    }

    }
    setState(169);
    pattern();
    setState(174);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::LBRACK

    || _la == FSGQLParser::LBRACE) {
      setState(172);
      _errHandler->sync(this);
      switch (_input->LA(1)) {
        case FSGQLParser::LBRACE: {
          setState(170);
          attrFilter();
          break;
        }

        case FSGQLParser::LBRACK: {
          setState(171);
          selector();
          break;
        }

      default:
        throw NoViableAltException(this);
      }
      setState(176);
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
  enterRule(_localctx, 24, FSGQLParser::RulePattern);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(186);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::STAR: {
        enterOuterAlt(_localctx, 1);
        setState(177);
        match(FSGQLParser::STAR);
        break;
      }

      case FSGQLParser::EQ: {
        enterOuterAlt(_localctx, 2);
        setState(178);
        match(FSGQLParser::EQ);
        setState(181);
        _errHandler->sync(this);
        switch (_input->LA(1)) {
          case FSGQLParser::STRING: {
            setState(179);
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
          case FSGQLParser::ID: {
            setState(180);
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
        setState(183);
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
      case FSGQLParser::ID: {
        enterOuterAlt(_localctx, 4);
        setState(184);
        labelWord();
        break;
      }

      case FSGQLParser::NODEREF: {
        enterOuterAlt(_localctx, 5);
        setState(185);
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
  enterRule(_localctx, 26, FSGQLParser::RuleLabelWord);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(190);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::ID: {
        enterOuterAlt(_localctx, 1);
        setState(188);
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
      case FSGQLParser::ANY: {
        enterOuterAlt(_localctx, 2);
        setState(189);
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
  enterRule(_localctx, 28, FSGQLParser::RuleAttrFilter);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(192);
    match(FSGQLParser::LBRACE);
    setState(193);
    attrCond();
    setState(198);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::AND

    || _la == FSGQLParser::COMMA) {
      setState(194);
      _la = _input->LA(1);
      if (!(_la == FSGQLParser::AND

      || _la == FSGQLParser::COMMA)) {
      _errHandler->recoverInline(this);
      }
      else {
        _errHandler->reportMatch(this);
        consume();
      }
      setState(195);
      attrCond();
      setState(200);
      _errHandler->sync(this);
      _la = _input->LA(1);
    }
    setState(201);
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
  enterRule(_localctx, 30, FSGQLParser::RuleAttrCond);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(203);
    anyWord();
    setState(204);
    cmpOp();
    setState(205);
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
  enterRule(_localctx, 32, FSGQLParser::RuleCmpOp);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(207);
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
  enterRule(_localctx, 34, FSGQLParser::RuleSignedNumber);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(210);
    _errHandler->sync(this);

    _la = _input->LA(1);
    if (_la == FSGQLParser::MINUS) {
      setState(209);
      match(FSGQLParser::MINUS);
    }
    setState(212);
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
  enterRule(_localctx, 36, FSGQLParser::RuleSelector);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(214);
    match(FSGQLParser::LBRACK);
    setState(215);
    selectorBody();
    setState(216);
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
  enterRule(_localctx, 38, FSGQLParser::RuleSelectorBody);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(234);
    _errHandler->sync(this);
    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 26, _ctx)) {
    case 1: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::IndexSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 1);
      setState(218);
      index();
      break;
    }

    case 2: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::ExtremeSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 2);
      setState(219);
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
      setState(220);
      index();
      setState(221);
      match(FSGQLParser::FROM);
      setState(222);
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
      setState(224);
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
      setState(225);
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
      setState(226);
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
      setState(227);
      match(FSGQLParser::COLUMN);
      break;
    }

    case 6: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::ColumnSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 6);
      setState(228);
      match(FSGQLParser::COLUMN);
      setState(229);
      index();
      break;
    }

    case 7: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::NamedRowSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 7);
      setState(230);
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
      setState(231);
      match(FSGQLParser::ROW);
      break;
    }

    case 8: {
      _localctx = dynamic_cast<SelectorBodyContext *>(_tracker.createInstance<FSGQLParser::RowSelectorContext>(_localctx));
      enterOuterAlt(_localctx, 8);
      setState(232);
      match(FSGQLParser::ROW);
      setState(233);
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
  enterRule(_localctx, 40, FSGQLParser::RuleIndex);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(242);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::MINUS:
      case FSGQLParser::INT: {
        enterOuterAlt(_localctx, 1);
        setState(237);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::MINUS) {
          setState(236);
          match(FSGQLParser::MINUS);
        }
        setState(239);
        match(FSGQLParser::INT);
        break;
      }

      case FSGQLParser::ORDINAL: {
        enterOuterAlt(_localctx, 2);
        setState(240);
        match(FSGQLParser::ORDINAL);
        break;
      }

      case FSGQLParser::LAST: {
        enterOuterAlt(_localctx, 3);
        setState(241);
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
  enterRule(_localctx, 42, FSGQLParser::RulePredicates);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(244);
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
  enterRule(_localctx, 44, FSGQLParser::RulePredOr);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(246);
    predAnd();
    setState(251);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::OR) {
      setState(247);
      match(FSGQLParser::OR);
      setState(248);
      predAnd();
      setState(253);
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
  enterRule(_localctx, 46, FSGQLParser::RulePredAnd);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(254);
    predNot();
    setState(259);
    _errHandler->sync(this);
    _la = _input->LA(1);
    while (_la == FSGQLParser::AND) {
      setState(255);
      match(FSGQLParser::AND);
      setState(256);
      predNot();
      setState(261);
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
  enterRule(_localctx, 48, FSGQLParser::RulePredNot);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(269);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::NOT: {
        enterOuterAlt(_localctx, 1);
        setState(262);
        match(FSGQLParser::NOT);
        setState(263);
        predNot();
        break;
      }

      case FSGQLParser::LPAREN: {
        enterOuterAlt(_localctx, 2);
        setState(264);
        match(FSGQLParser::LPAREN);
        setState(265);
        predOr();
        setState(266);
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
        setState(268);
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
  enterRule(_localctx, 50, FSGQLParser::RulePredicate);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(271);
    spatialOp();
    setState(273);
    _errHandler->sync(this);

    switch (getInterpreter<atn::ParserATNSimulator>()->adaptivePredict(_input, 32, _ctx)) {
    case 1: {
      setState(272);
      distance();
      break;
    }

    }
    setState(275);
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
  enterRule(_localctx, 52, FSGQLParser::RuleSpatialOp);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(295);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::NEAR: {
        enterOuterAlt(_localctx, 1);
        setState(277);
        match(FSGQLParser::NEAR);
        break;
      }

      case FSGQLParser::NEXT: {
        enterOuterAlt(_localctx, 2);
        setState(278);
        match(FSGQLParser::NEXT);
        setState(279);
        match(FSGQLParser::TO);
        break;
      }

      case FSGQLParser::ON: {
        enterOuterAlt(_localctx, 3);
        setState(280);
        match(FSGQLParser::ON);
        break;
      }

      case FSGQLParser::IN: {
        enterOuterAlt(_localctx, 4);
        setState(281);
        match(FSGQLParser::IN);
        break;
      }

      case FSGQLParser::INSIDE: {
        enterOuterAlt(_localctx, 5);
        setState(282);
        match(FSGQLParser::INSIDE);
        break;
      }

      case FSGQLParser::ABOVE: {
        enterOuterAlt(_localctx, 6);
        setState(283);
        match(FSGQLParser::ABOVE);
        break;
      }

      case FSGQLParser::BELOW: {
        enterOuterAlt(_localctx, 7);
        setState(284);
        match(FSGQLParser::BELOW);
        break;
      }

      case FSGQLParser::LEFT: {
        enterOuterAlt(_localctx, 8);
        setState(285);
        match(FSGQLParser::LEFT);
        setState(286);
        match(FSGQLParser::OF);
        break;
      }

      case FSGQLParser::RIGHT: {
        enterOuterAlt(_localctx, 9);
        setState(287);
        match(FSGQLParser::RIGHT);
        setState(288);
        match(FSGQLParser::OF);
        break;
      }

      case FSGQLParser::NEAREST: {
        enterOuterAlt(_localctx, 10);
        setState(289);
        match(FSGQLParser::NEAREST);
        setState(291);
        _errHandler->sync(this);

        _la = _input->LA(1);
        if (_la == FSGQLParser::TO) {
          setState(290);
          match(FSGQLParser::TO);
        }
        break;
      }

      case FSGQLParser::FARTHEST: {
        enterOuterAlt(_localctx, 11);
        setState(293);
        match(FSGQLParser::FARTHEST);
        setState(294);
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
  enterRule(_localctx, 54, FSGQLParser::RuleDistance);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(297);
    match(FSGQLParser::LPAREN);
    setState(298);
    _la = _input->LA(1);
    if (!(_la == FSGQLParser::FLOAT

    || _la == FSGQLParser::INT)) {
    _errHandler->recoverInline(this);
    }
    else {
      _errHandler->reportMatch(this);
      consume();
    }
    setState(300);
    _errHandler->sync(this);

    _la = _input->LA(1);
    if (_la == FSGQLParser::ID) {
      setState(299);
      dynamic_cast<DistanceContext *>(_localctx)->unit = match(FSGQLParser::ID);
    }
    setState(302);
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
  enterRule(_localctx, 56, FSGQLParser::RuleReference);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(309);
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
      case FSGQLParser::EQ:
      case FSGQLParser::STAR:
      case FSGQLParser::STRING:
      case FSGQLParser::NODEREF:
      case FSGQLParser::ID: {
        enterOuterAlt(_localctx, 1);
        setState(304);
        term();
        break;
      }

      case FSGQLParser::LPAREN: {
        enterOuterAlt(_localctx, 2);
        setState(305);
        match(FSGQLParser::LPAREN);
        setState(306);
        chain();
        setState(307);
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
  enterRule(_localctx, 58, FSGQLParser::RuleSoftKeyword);
  size_t _la = 0;

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    enterOuterAlt(_localctx, 1);
    setState(311);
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
      | (1ULL << FSGQLParser::ANY))) != 0))) {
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
  enterRule(_localctx, 60, FSGQLParser::RuleAnyWord);

  auto onExit = finally([=] {
    exitRule();
  });
  try {
    setState(315);
    _errHandler->sync(this);
    switch (_input->LA(1)) {
      case FSGQLParser::ID: {
        enterOuterAlt(_localctx, 1);
        setState(313);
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
      case FSGQLParser::ANY: {
        enterOuterAlt(_localctx, 2);
        setState(314);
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
  "query", "statement", "answer", "sceneClause", "nodeRef", "chain", "link", 
  "arrow", "edgeFilter", "edgeCond", "chainTerm", "term", "pattern", "labelWord", 
  "attrFilter", "attrCond", "cmpOp", "signedNumber", "selector", "selectorBody", 
  "index", "predicates", "predOr", "predAnd", "predNot", "predicate", "spatialOp", 
  "distance", "reference", "softKeyword", "anyWord"
};

std::vector<std::string> FSGQLParser::_literalNames = {
  "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", 
  "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", 
  "", "", "", "", "", "", "'<='", "'>='", "'!='", "'=='", "'<'", "'>'", 
  "'='", "'-'", "'*'", "':'", "','", "';'", "'['", "']'", "'{'", "'}'", 
  "'('", "')'"
};

std::vector<std::string> FSGQLParser::_symbolicNames = {
  "", "FIND", "COUNT", "EXPLAIN", "SHOW", "PATH", "IN", "SCENE", "OF", "NEAR", 
  "NEXT", "TO", "ON", "INSIDE", "ABOVE", "BELOW", "LEFT", "RIGHT", "NEAREST", 
  "FARTHEST", "FROM", "AND", "OR", "NOT", "TOP", "BOTTOM", "MIDDLE", "LAST", 
  "FIRST", "LEFTMOST", "RIGHTMOST", "COLUMN", "ROW", "REMOTE", "PART", "CONFIRMED", 
  "PROVISIONAL", "ANY", "LLARROW", "LARROW", "RRARROW", "RARROW", "LE", 
  "GE", "NE", "EQEQ", "LT", "GT", "EQ", "MINUS", "STAR", "COLON", "COMMA", 
  "SEMI", "LBRACK", "RBRACK", "LBRACE", "RBRACE", "LPAREN", "RPAREN", "ORDINAL", 
  "FLOAT", "INT", "STRING", "NODEREF", "ID", "WS"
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
    0x3, 0x44, 0x140, 0x4, 0x2, 0x9, 0x2, 0x4, 0x3, 0x9, 0x3, 0x4, 0x4, 
    0x9, 0x4, 0x4, 0x5, 0x9, 0x5, 0x4, 0x6, 0x9, 0x6, 0x4, 0x7, 0x9, 0x7, 
    0x4, 0x8, 0x9, 0x8, 0x4, 0x9, 0x9, 0x9, 0x4, 0xa, 0x9, 0xa, 0x4, 0xb, 
    0x9, 0xb, 0x4, 0xc, 0x9, 0xc, 0x4, 0xd, 0x9, 0xd, 0x4, 0xe, 0x9, 0xe, 
    0x4, 0xf, 0x9, 0xf, 0x4, 0x10, 0x9, 0x10, 0x4, 0x11, 0x9, 0x11, 0x4, 
    0x12, 0x9, 0x12, 0x4, 0x13, 0x9, 0x13, 0x4, 0x14, 0x9, 0x14, 0x4, 0x15, 
    0x9, 0x15, 0x4, 0x16, 0x9, 0x16, 0x4, 0x17, 0x9, 0x17, 0x4, 0x18, 0x9, 
    0x18, 0x4, 0x19, 0x9, 0x19, 0x4, 0x1a, 0x9, 0x1a, 0x4, 0x1b, 0x9, 0x1b, 
    0x4, 0x1c, 0x9, 0x1c, 0x4, 0x1d, 0x9, 0x1d, 0x4, 0x1e, 0x9, 0x1e, 0x4, 
    0x1f, 0x9, 0x1f, 0x4, 0x20, 0x9, 0x20, 0x3, 0x2, 0x3, 0x2, 0x5, 0x2, 
    0x43, 0xa, 0x2, 0x3, 0x2, 0x3, 0x2, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 
    0x3, 0x5, 0x3, 0x4b, 0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x4f, 0xa, 
    0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x55, 0xa, 0x3, 
    0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x59, 0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 
    0x3, 0x5d, 0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x62, 0xa, 
    0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x66, 0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 
    0x3, 0x3, 0x5, 0x3, 0x6b, 0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 
    0x3, 0x70, 0xa, 0x3, 0x3, 0x3, 0x3, 0x3, 0x5, 0x3, 0x74, 0xa, 0x3, 0x5, 
    0x3, 0x76, 0xa, 0x3, 0x3, 0x4, 0x3, 0x4, 0x5, 0x4, 0x7a, 0xa, 0x4, 0x3, 
    0x4, 0x3, 0x4, 0x3, 0x5, 0x3, 0x5, 0x3, 0x5, 0x3, 0x5, 0x3, 0x6, 0x3, 
    0x6, 0x3, 0x7, 0x3, 0x7, 0x3, 0x7, 0x3, 0x7, 0x7, 0x7, 0x88, 0xa, 0x7, 
    0xc, 0x7, 0xe, 0x7, 0x8b, 0xb, 0x7, 0x3, 0x8, 0x3, 0x8, 0x5, 0x8, 0x8f, 
    0xa, 0x8, 0x3, 0x9, 0x3, 0x9, 0x3, 0xa, 0x3, 0xa, 0x3, 0xa, 0x3, 0xa, 
    0x7, 0xa, 0x97, 0xa, 0xa, 0xc, 0xa, 0xe, 0xa, 0x9a, 0xb, 0xa, 0x3, 0xa, 
    0x3, 0xa, 0x3, 0xb, 0x3, 0xb, 0x3, 0xb, 0x3, 0xb, 0x5, 0xb, 0xa2, 0xa, 
    0xb, 0x3, 0xc, 0x3, 0xc, 0x5, 0xc, 0xa6, 0xa, 0xc, 0x3, 0xd, 0x3, 0xd, 
    0x5, 0xd, 0xaa, 0xa, 0xd, 0x3, 0xd, 0x3, 0xd, 0x3, 0xd, 0x7, 0xd, 0xaf, 
    0xa, 0xd, 0xc, 0xd, 0xe, 0xd, 0xb2, 0xb, 0xd, 0x3, 0xe, 0x3, 0xe, 0x3, 
    0xe, 0x3, 0xe, 0x5, 0xe, 0xb8, 0xa, 0xe, 0x3, 0xe, 0x3, 0xe, 0x3, 0xe, 
    0x5, 0xe, 0xbd, 0xa, 0xe, 0x3, 0xf, 0x3, 0xf, 0x5, 0xf, 0xc1, 0xa, 0xf, 
    0x3, 0x10, 0x3, 0x10, 0x3, 0x10, 0x3, 0x10, 0x7, 0x10, 0xc7, 0xa, 0x10, 
    0xc, 0x10, 0xe, 0x10, 0xca, 0xb, 0x10, 0x3, 0x10, 0x3, 0x10, 0x3, 0x11, 
    0x3, 0x11, 0x3, 0x11, 0x3, 0x11, 0x3, 0x12, 0x3, 0x12, 0x3, 0x13, 0x5, 
    0x13, 0xd5, 0xa, 0x13, 0x3, 0x13, 0x3, 0x13, 0x3, 0x14, 0x3, 0x14, 0x3, 
    0x14, 0x3, 0x14, 0x3, 0x15, 0x3, 0x15, 0x3, 0x15, 0x3, 0x15, 0x3, 0x15, 
    0x3, 0x15, 0x3, 0x15, 0x3, 0x15, 0x3, 0x15, 0x3, 0x15, 0x3, 0x15, 0x3, 
    0x15, 0x3, 0x15, 0x3, 0x15, 0x3, 0x15, 0x3, 0x15, 0x5, 0x15, 0xed, 0xa, 
    0x15, 0x3, 0x16, 0x5, 0x16, 0xf0, 0xa, 0x16, 0x3, 0x16, 0x3, 0x16, 0x3, 
    0x16, 0x5, 0x16, 0xf5, 0xa, 0x16, 0x3, 0x17, 0x3, 0x17, 0x3, 0x18, 0x3, 
    0x18, 0x3, 0x18, 0x7, 0x18, 0xfc, 0xa, 0x18, 0xc, 0x18, 0xe, 0x18, 0xff, 
    0xb, 0x18, 0x3, 0x19, 0x3, 0x19, 0x3, 0x19, 0x7, 0x19, 0x104, 0xa, 0x19, 
    0xc, 0x19, 0xe, 0x19, 0x107, 0xb, 0x19, 0x3, 0x1a, 0x3, 0x1a, 0x3, 0x1a, 
    0x3, 0x1a, 0x3, 0x1a, 0x3, 0x1a, 0x3, 0x1a, 0x5, 0x1a, 0x110, 0xa, 0x1a, 
    0x3, 0x1b, 0x3, 0x1b, 0x5, 0x1b, 0x114, 0xa, 0x1b, 0x3, 0x1b, 0x3, 0x1b, 
    0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 
    0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 
    0x3, 0x1c, 0x5, 0x1c, 0x126, 0xa, 0x1c, 0x3, 0x1c, 0x3, 0x1c, 0x5, 0x1c, 
    0x12a, 0xa, 0x1c, 0x3, 0x1d, 0x3, 0x1d, 0x3, 0x1d, 0x5, 0x1d, 0x12f, 
    0xa, 0x1d, 0x3, 0x1d, 0x3, 0x1d, 0x3, 0x1e, 0x3, 0x1e, 0x3, 0x1e, 0x3, 
    0x1e, 0x3, 0x1e, 0x5, 0x1e, 0x138, 0xa, 0x1e, 0x3, 0x1f, 0x3, 0x1f, 
    0x3, 0x20, 0x3, 0x20, 0x5, 0x20, 0x13e, 0xa, 0x20, 0x3, 0x20, 0x2, 0x2, 
    0x21, 0x2, 0x4, 0x6, 0x8, 0xa, 0xc, 0xe, 0x10, 0x12, 0x14, 0x16, 0x18, 
    0x1a, 0x1c, 0x1e, 0x20, 0x22, 0x24, 0x26, 0x28, 0x2a, 0x2c, 0x2e, 0x30, 
    0x32, 0x34, 0x36, 0x38, 0x3a, 0x3c, 0x3e, 0x2, 0x10, 0x3, 0x2, 0x3, 
    0x4, 0x4, 0x2, 0x40, 0x41, 0x43, 0x43, 0x3, 0x2, 0x40, 0x42, 0x3, 0x2, 
    0x28, 0x2b, 0x4, 0x2, 0x17, 0x17, 0x36, 0x36, 0x3, 0x2, 0x2c, 0x32, 
    0x3, 0x2, 0x3f, 0x40, 0x4, 0x2, 0x1a, 0x1c, 0x1e, 0x20, 0x4, 0x2, 0x12, 
    0x13, 0x1a, 0x1b, 0x3, 0x2, 0x1a, 0x1b, 0x3, 0x2, 0x12, 0x13, 0x4, 0x2, 
    0x12, 0x13, 0x1c, 0x1c, 0x3, 0x2, 0x1a, 0x1c, 0x4, 0x2, 0x16, 0x16, 
    0x1a, 0x27, 0x2, 0x15e, 0x2, 0x40, 0x3, 0x2, 0x2, 0x2, 0x4, 0x75, 0x3, 
    0x2, 0x2, 0x2, 0x6, 0x79, 0x3, 0x2, 0x2, 0x2, 0x8, 0x7d, 0x3, 0x2, 0x2, 
    0x2, 0xa, 0x81, 0x3, 0x2, 0x2, 0x2, 0xc, 0x83, 0x3, 0x2, 0x2, 0x2, 0xe, 
    0x8c, 0x3, 0x2, 0x2, 0x2, 0x10, 0x90, 0x3, 0x2, 0x2, 0x2, 0x12, 0x92, 
    0x3, 0x2, 0x2, 0x2, 0x14, 0x9d, 0x3, 0x2, 0x2, 0x2, 0x16, 0xa3, 0x3, 
    0x2, 0x2, 0x2, 0x18, 0xa9, 0x3, 0x2, 0x2, 0x2, 0x1a, 0xbc, 0x3, 0x2, 
    0x2, 0x2, 0x1c, 0xc0, 0x3, 0x2, 0x2, 0x2, 0x1e, 0xc2, 0x3, 0x2, 0x2, 
    0x2, 0x20, 0xcd, 0x3, 0x2, 0x2, 0x2, 0x22, 0xd1, 0x3, 0x2, 0x2, 0x2, 
    0x24, 0xd4, 0x3, 0x2, 0x2, 0x2, 0x26, 0xd8, 0x3, 0x2, 0x2, 0x2, 0x28, 
    0xec, 0x3, 0x2, 0x2, 0x2, 0x2a, 0xf4, 0x3, 0x2, 0x2, 0x2, 0x2c, 0xf6, 
    0x3, 0x2, 0x2, 0x2, 0x2e, 0xf8, 0x3, 0x2, 0x2, 0x2, 0x30, 0x100, 0x3, 
    0x2, 0x2, 0x2, 0x32, 0x10f, 0x3, 0x2, 0x2, 0x2, 0x34, 0x111, 0x3, 0x2, 
    0x2, 0x2, 0x36, 0x129, 0x3, 0x2, 0x2, 0x2, 0x38, 0x12b, 0x3, 0x2, 0x2, 
    0x2, 0x3a, 0x137, 0x3, 0x2, 0x2, 0x2, 0x3c, 0x139, 0x3, 0x2, 0x2, 0x2, 
    0x3e, 0x13d, 0x3, 0x2, 0x2, 0x2, 0x40, 0x42, 0x5, 0x4, 0x3, 0x2, 0x41, 
    0x43, 0x7, 0x37, 0x2, 0x2, 0x42, 0x41, 0x3, 0x2, 0x2, 0x2, 0x42, 0x43, 
    0x3, 0x2, 0x2, 0x2, 0x43, 0x44, 0x3, 0x2, 0x2, 0x2, 0x44, 0x45, 0x7, 
    0x2, 0x2, 0x3, 0x45, 0x3, 0x3, 0x2, 0x2, 0x2, 0x46, 0x4a, 0x7, 0x3, 
    0x2, 0x2, 0x47, 0x48, 0x5, 0x6, 0x4, 0x2, 0x48, 0x49, 0x7, 0xa, 0x2, 
    0x2, 0x49, 0x4b, 0x3, 0x2, 0x2, 0x2, 0x4a, 0x47, 0x3, 0x2, 0x2, 0x2, 
    0x4a, 0x4b, 0x3, 0x2, 0x2, 0x2, 0x4b, 0x4c, 0x3, 0x2, 0x2, 0x2, 0x4c, 
    0x4e, 0x5, 0xc, 0x7, 0x2, 0x4d, 0x4f, 0x5, 0x8, 0x5, 0x2, 0x4e, 0x4d, 
    0x3, 0x2, 0x2, 0x2, 0x4e, 0x4f, 0x3, 0x2, 0x2, 0x2, 0x4f, 0x76, 0x3, 
    0x2, 0x2, 0x2, 0x50, 0x54, 0x7, 0x4, 0x2, 0x2, 0x51, 0x52, 0x5, 0x6, 
    0x4, 0x2, 0x52, 0x53, 0x7, 0xa, 0x2, 0x2, 0x53, 0x55, 0x3, 0x2, 0x2, 
    0x2, 0x54, 0x51, 0x3, 0x2, 0x2, 0x2, 0x54, 0x55, 0x3, 0x2, 0x2, 0x2, 
    0x55, 0x56, 0x3, 0x2, 0x2, 0x2, 0x56, 0x58, 0x5, 0xc, 0x7, 0x2, 0x57, 
    0x59, 0x5, 0x8, 0x5, 0x2, 0x58, 0x57, 0x3, 0x2, 0x2, 0x2, 0x58, 0x59, 
    0x3, 0x2, 0x2, 0x2, 0x59, 0x76, 0x3, 0x2, 0x2, 0x2, 0x5a, 0x5c, 0x7, 
    0x5, 0x2, 0x2, 0x5b, 0x5d, 0x9, 0x2, 0x2, 0x2, 0x5c, 0x5b, 0x3, 0x2, 
    0x2, 0x2, 0x5c, 0x5d, 0x3, 0x2, 0x2, 0x2, 0x5d, 0x61, 0x3, 0x2, 0x2, 
    0x2, 0x5e, 0x5f, 0x5, 0x6, 0x4, 0x2, 0x5f, 0x60, 0x7, 0xa, 0x2, 0x2, 
    0x60, 0x62, 0x3, 0x2, 0x2, 0x2, 0x61, 0x5e, 0x3, 0x2, 0x2, 0x2, 0x61, 
    0x62, 0x3, 0x2, 0x2, 0x2, 0x62, 0x63, 0x3, 0x2, 0x2, 0x2, 0x63, 0x65, 
    0x5, 0xc, 0x7, 0x2, 0x64, 0x66, 0x5, 0x8, 0x5, 0x2, 0x65, 0x64, 0x3, 
    0x2, 0x2, 0x2, 0x65, 0x66, 0x3, 0x2, 0x2, 0x2, 0x66, 0x76, 0x3, 0x2, 
    0x2, 0x2, 0x67, 0x68, 0x7, 0x6, 0x2, 0x2, 0x68, 0x6a, 0x5, 0xa, 0x6, 
    0x2, 0x69, 0x6b, 0x5, 0x8, 0x5, 0x2, 0x6a, 0x69, 0x3, 0x2, 0x2, 0x2, 
    0x6a, 0x6b, 0x3, 0x2, 0x2, 0x2, 0x6b, 0x76, 0x3, 0x2, 0x2, 0x2, 0x6c, 
    0x6d, 0x7, 0x7, 0x2, 0x2, 0x6d, 0x6f, 0x5, 0xa, 0x6, 0x2, 0x6e, 0x70, 
    0x5, 0x8, 0x5, 0x2, 0x6f, 0x6e, 0x3, 0x2, 0x2, 0x2, 0x6f, 0x70, 0x3, 
    0x2, 0x2, 0x2, 0x70, 0x76, 0x3, 0x2, 0x2, 0x2, 0x71, 0x73, 0x5, 0xc, 
    0x7, 0x2, 0x72, 0x74, 0x5, 0x8, 0x5, 0x2, 0x73, 0x72, 0x3, 0x2, 0x2, 
    0x2, 0x73, 0x74, 0x3, 0x2, 0x2, 0x2, 0x74, 0x76, 0x3, 0x2, 0x2, 0x2, 
    0x75, 0x46, 0x3, 0x2, 0x2, 0x2, 0x75, 0x50, 0x3, 0x2, 0x2, 0x2, 0x75, 
    0x5a, 0x3, 0x2, 0x2, 0x2, 0x75, 0x67, 0x3, 0x2, 0x2, 0x2, 0x75, 0x6c, 
    0x3, 0x2, 0x2, 0x2, 0x75, 0x71, 0x3, 0x2, 0x2, 0x2, 0x76, 0x5, 0x3, 
    0x2, 0x2, 0x2, 0x77, 0x78, 0x7, 0x43, 0x2, 0x2, 0x78, 0x7a, 0x7, 0x35, 
    0x2, 0x2, 0x79, 0x77, 0x3, 0x2, 0x2, 0x2, 0x79, 0x7a, 0x3, 0x2, 0x2, 
    0x2, 0x7a, 0x7b, 0x3, 0x2, 0x2, 0x2, 0x7b, 0x7c, 0x5, 0x1a, 0xe, 0x2, 
    0x7c, 0x7, 0x3, 0x2, 0x2, 0x2, 0x7d, 0x7e, 0x7, 0x8, 0x2, 0x2, 0x7e, 
    0x7f, 0x7, 0x9, 0x2, 0x2, 0x7f, 0x80, 0x9, 0x3, 0x2, 0x2, 0x80, 0x9, 
    0x3, 0x2, 0x2, 0x2, 0x81, 0x82, 0x9, 0x4, 0x2, 0x2, 0x82, 0xb, 0x3, 
    0x2, 0x2, 0x2, 0x83, 0x89, 0x5, 0x16, 0xc, 0x2, 0x84, 0x85, 0x5, 0xe, 
    0x8, 0x2, 0x85, 0x86, 0x5, 0x16, 0xc, 0x2, 0x86, 0x88, 0x3, 0x2, 0x2, 
    0x2, 0x87, 0x84, 0x3, 0x2, 0x2, 0x2, 0x88, 0x8b, 0x3, 0x2, 0x2, 0x2, 
    0x89, 0x87, 0x3, 0x2, 0x2, 0x2, 0x89, 0x8a, 0x3, 0x2, 0x2, 0x2, 0x8a, 
    0xd, 0x3, 0x2, 0x2, 0x2, 0x8b, 0x89, 0x3, 0x2, 0x2, 0x2, 0x8c, 0x8e, 
    0x5, 0x10, 0x9, 0x2, 0x8d, 0x8f, 0x5, 0x12, 0xa, 0x2, 0x8e, 0x8d, 0x3, 
    0x2, 0x2, 0x2, 0x8e, 0x8f, 0x3, 0x2, 0x2, 0x2, 0x8f, 0xf, 0x3, 0x2, 
    0x2, 0x2, 0x90, 0x91, 0x9, 0x5, 0x2, 0x2, 0x91, 0x11, 0x3, 0x2, 0x2, 
    0x2, 0x92, 0x93, 0x7, 0x38, 0x2, 0x2, 0x93, 0x98, 0x5, 0x14, 0xb, 0x2, 
    0x94, 0x95, 0x7, 0x36, 0x2, 0x2, 0x95, 0x97, 0x5, 0x14, 0xb, 0x2, 0x96, 
    0x94, 0x3, 0x2, 0x2, 0x2, 0x97, 0x9a, 0x3, 0x2, 0x2, 0x2, 0x98, 0x96, 
    0x3, 0x2, 0x2, 0x2, 0x98, 0x99, 0x3, 0x2, 0x2, 0x2, 0x99, 0x9b, 0x3, 
    0x2, 0x2, 0x2, 0x9a, 0x98, 0x3, 0x2, 0x2, 0x2, 0x9b, 0x9c, 0x7, 0x39, 
    0x2, 0x2, 0x9c, 0x13, 0x3, 0x2, 0x2, 0x2, 0x9d, 0xa1, 0x5, 0x3e, 0x20, 
    0x2, 0x9e, 0x9f, 0x5, 0x22, 0x12, 0x2, 0x9f, 0xa0, 0x5, 0x24, 0x13, 
    0x2, 0xa0, 0xa2, 0x3, 0x2, 0x2, 0x2, 0xa1, 0x9e, 0x3, 0x2, 0x2, 0x2, 
    0xa1, 0xa2, 0x3, 0x2, 0x2, 0x2, 0xa2, 0x15, 0x3, 0x2, 0x2, 0x2, 0xa3, 
    0xa5, 0x5, 0x18, 0xd, 0x2, 0xa4, 0xa6, 0x5, 0x2c, 0x17, 0x2, 0xa5, 0xa4, 
    0x3, 0x2, 0x2, 0x2, 0xa5, 0xa6, 0x3, 0x2, 0x2, 0x2, 0xa6, 0x17, 0x3, 
    0x2, 0x2, 0x2, 0xa7, 0xa8, 0x7, 0x43, 0x2, 0x2, 0xa8, 0xaa, 0x7, 0x35, 
    0x2, 0x2, 0xa9, 0xa7, 0x3, 0x2, 0x2, 0x2, 0xa9, 0xaa, 0x3, 0x2, 0x2, 
    0x2, 0xaa, 0xab, 0x3, 0x2, 0x2, 0x2, 0xab, 0xb0, 0x5, 0x1a, 0xe, 0x2, 
    0xac, 0xaf, 0x5, 0x1e, 0x10, 0x2, 0xad, 0xaf, 0x5, 0x26, 0x14, 0x2, 
    0xae, 0xac, 0x3, 0x2, 0x2, 0x2, 0xae, 0xad, 0x3, 0x2, 0x2, 0x2, 0xaf, 
    0xb2, 0x3, 0x2, 0x2, 0x2, 0xb0, 0xae, 0x3, 0x2, 0x2, 0x2, 0xb0, 0xb1, 
    0x3, 0x2, 0x2, 0x2, 0xb1, 0x19, 0x3, 0x2, 0x2, 0x2, 0xb2, 0xb0, 0x3, 
    0x2, 0x2, 0x2, 0xb3, 0xbd, 0x7, 0x34, 0x2, 0x2, 0xb4, 0xb7, 0x7, 0x32, 
    0x2, 0x2, 0xb5, 0xb8, 0x7, 0x41, 0x2, 0x2, 0xb6, 0xb8, 0x5, 0x1c, 0xf, 
    0x2, 0xb7, 0xb5, 0x3, 0x2, 0x2, 0x2, 0xb7, 0xb6, 0x3, 0x2, 0x2, 0x2, 
    0xb8, 0xbd, 0x3, 0x2, 0x2, 0x2, 0xb9, 0xbd, 0x7, 0x41, 0x2, 0x2, 0xba, 
    0xbd, 0x5, 0x1c, 0xf, 0x2, 0xbb, 0xbd, 0x7, 0x42, 0x2, 0x2, 0xbc, 0xb3, 
    0x3, 0x2, 0x2, 0x2, 0xbc, 0xb4, 0x3, 0x2, 0x2, 0x2, 0xbc, 0xb9, 0x3, 
    0x2, 0x2, 0x2, 0xbc, 0xba, 0x3, 0x2, 0x2, 0x2, 0xbc, 0xbb, 0x3, 0x2, 
    0x2, 0x2, 0xbd, 0x1b, 0x3, 0x2, 0x2, 0x2, 0xbe, 0xc1, 0x7, 0x43, 0x2, 
    0x2, 0xbf, 0xc1, 0x5, 0x3c, 0x1f, 0x2, 0xc0, 0xbe, 0x3, 0x2, 0x2, 0x2, 
    0xc0, 0xbf, 0x3, 0x2, 0x2, 0x2, 0xc1, 0x1d, 0x3, 0x2, 0x2, 0x2, 0xc2, 
    0xc3, 0x7, 0x3a, 0x2, 0x2, 0xc3, 0xc8, 0x5, 0x20, 0x11, 0x2, 0xc4, 0xc5, 
    0x9, 0x6, 0x2, 0x2, 0xc5, 0xc7, 0x5, 0x20, 0x11, 0x2, 0xc6, 0xc4, 0x3, 
    0x2, 0x2, 0x2, 0xc7, 0xca, 0x3, 0x2, 0x2, 0x2, 0xc8, 0xc6, 0x3, 0x2, 
    0x2, 0x2, 0xc8, 0xc9, 0x3, 0x2, 0x2, 0x2, 0xc9, 0xcb, 0x3, 0x2, 0x2, 
    0x2, 0xca, 0xc8, 0x3, 0x2, 0x2, 0x2, 0xcb, 0xcc, 0x7, 0x3b, 0x2, 0x2, 
    0xcc, 0x1f, 0x3, 0x2, 0x2, 0x2, 0xcd, 0xce, 0x5, 0x3e, 0x20, 0x2, 0xce, 
    0xcf, 0x5, 0x22, 0x12, 0x2, 0xcf, 0xd0, 0x5, 0x24, 0x13, 0x2, 0xd0, 
    0x21, 0x3, 0x2, 0x2, 0x2, 0xd1, 0xd2, 0x9, 0x7, 0x2, 0x2, 0xd2, 0x23, 
    0x3, 0x2, 0x2, 0x2, 0xd3, 0xd5, 0x7, 0x33, 0x2, 0x2, 0xd4, 0xd3, 0x3, 
    0x2, 0x2, 0x2, 0xd4, 0xd5, 0x3, 0x2, 0x2, 0x2, 0xd5, 0xd6, 0x3, 0x2, 
    0x2, 0x2, 0xd6, 0xd7, 0x9, 0x8, 0x2, 0x2, 0xd7, 0x25, 0x3, 0x2, 0x2, 
    0x2, 0xd8, 0xd9, 0x7, 0x38, 0x2, 0x2, 0xd9, 0xda, 0x5, 0x28, 0x15, 0x2, 
    0xda, 0xdb, 0x7, 0x39, 0x2, 0x2, 0xdb, 0x27, 0x3, 0x2, 0x2, 0x2, 0xdc, 
    0xed, 0x5, 0x2a, 0x16, 0x2, 0xdd, 0xed, 0x9, 0x9, 0x2, 0x2, 0xde, 0xdf, 
    0x5, 0x2a, 0x16, 0x2, 0xdf, 0xe0, 0x7, 0x16, 0x2, 0x2, 0xe0, 0xe1, 0x9, 
    0xa, 0x2, 0x2, 0xe1, 0xed, 0x3, 0x2, 0x2, 0x2, 0xe2, 0xe3, 0x9, 0xb, 
    0x2, 0x2, 0xe3, 0xed, 0x9, 0xc, 0x2, 0x2, 0xe4, 0xe5, 0x9, 0xd, 0x2, 
    0x2, 0xe5, 0xed, 0x7, 0x21, 0x2, 0x2, 0xe6, 0xe7, 0x7, 0x21, 0x2, 0x2, 
    0xe7, 0xed, 0x5, 0x2a, 0x16, 0x2, 0xe8, 0xe9, 0x9, 0xe, 0x2, 0x2, 0xe9, 
    0xed, 0x7, 0x22, 0x2, 0x2, 0xea, 0xeb, 0x7, 0x22, 0x2, 0x2, 0xeb, 0xed, 
    0x5, 0x2a, 0x16, 0x2, 0xec, 0xdc, 0x3, 0x2, 0x2, 0x2, 0xec, 0xdd, 0x3, 
    0x2, 0x2, 0x2, 0xec, 0xde, 0x3, 0x2, 0x2, 0x2, 0xec, 0xe2, 0x3, 0x2, 
    0x2, 0x2, 0xec, 0xe4, 0x3, 0x2, 0x2, 0x2, 0xec, 0xe6, 0x3, 0x2, 0x2, 
    0x2, 0xec, 0xe8, 0x3, 0x2, 0x2, 0x2, 0xec, 0xea, 0x3, 0x2, 0x2, 0x2, 
    0xed, 0x29, 0x3, 0x2, 0x2, 0x2, 0xee, 0xf0, 0x7, 0x33, 0x2, 0x2, 0xef, 
    0xee, 0x3, 0x2, 0x2, 0x2, 0xef, 0xf0, 0x3, 0x2, 0x2, 0x2, 0xf0, 0xf1, 
    0x3, 0x2, 0x2, 0x2, 0xf1, 0xf5, 0x7, 0x40, 0x2, 0x2, 0xf2, 0xf5, 0x7, 
    0x3e, 0x2, 0x2, 0xf3, 0xf5, 0x7, 0x1d, 0x2, 0x2, 0xf4, 0xef, 0x3, 0x2, 
    0x2, 0x2, 0xf4, 0xf2, 0x3, 0x2, 0x2, 0x2, 0xf4, 0xf3, 0x3, 0x2, 0x2, 
    0x2, 0xf5, 0x2b, 0x3, 0x2, 0x2, 0x2, 0xf6, 0xf7, 0x5, 0x2e, 0x18, 0x2, 
    0xf7, 0x2d, 0x3, 0x2, 0x2, 0x2, 0xf8, 0xfd, 0x5, 0x30, 0x19, 0x2, 0xf9, 
    0xfa, 0x7, 0x18, 0x2, 0x2, 0xfa, 0xfc, 0x5, 0x30, 0x19, 0x2, 0xfb, 0xf9, 
    0x3, 0x2, 0x2, 0x2, 0xfc, 0xff, 0x3, 0x2, 0x2, 0x2, 0xfd, 0xfb, 0x3, 
    0x2, 0x2, 0x2, 0xfd, 0xfe, 0x3, 0x2, 0x2, 0x2, 0xfe, 0x2f, 0x3, 0x2, 
    0x2, 0x2, 0xff, 0xfd, 0x3, 0x2, 0x2, 0x2, 0x100, 0x105, 0x5, 0x32, 0x1a, 
    0x2, 0x101, 0x102, 0x7, 0x17, 0x2, 0x2, 0x102, 0x104, 0x5, 0x32, 0x1a, 
    0x2, 0x103, 0x101, 0x3, 0x2, 0x2, 0x2, 0x104, 0x107, 0x3, 0x2, 0x2, 
    0x2, 0x105, 0x103, 0x3, 0x2, 0x2, 0x2, 0x105, 0x106, 0x3, 0x2, 0x2, 
    0x2, 0x106, 0x31, 0x3, 0x2, 0x2, 0x2, 0x107, 0x105, 0x3, 0x2, 0x2, 0x2, 
    0x108, 0x109, 0x7, 0x19, 0x2, 0x2, 0x109, 0x110, 0x5, 0x32, 0x1a, 0x2, 
    0x10a, 0x10b, 0x7, 0x3c, 0x2, 0x2, 0x10b, 0x10c, 0x5, 0x2e, 0x18, 0x2, 
    0x10c, 0x10d, 0x7, 0x3d, 0x2, 0x2, 0x10d, 0x110, 0x3, 0x2, 0x2, 0x2, 
    0x10e, 0x110, 0x5, 0x34, 0x1b, 0x2, 0x10f, 0x108, 0x3, 0x2, 0x2, 0x2, 
    0x10f, 0x10a, 0x3, 0x2, 0x2, 0x2, 0x10f, 0x10e, 0x3, 0x2, 0x2, 0x2, 
    0x110, 0x33, 0x3, 0x2, 0x2, 0x2, 0x111, 0x113, 0x5, 0x36, 0x1c, 0x2, 
    0x112, 0x114, 0x5, 0x38, 0x1d, 0x2, 0x113, 0x112, 0x3, 0x2, 0x2, 0x2, 
    0x113, 0x114, 0x3, 0x2, 0x2, 0x2, 0x114, 0x115, 0x3, 0x2, 0x2, 0x2, 
    0x115, 0x116, 0x5, 0x3a, 0x1e, 0x2, 0x116, 0x35, 0x3, 0x2, 0x2, 0x2, 
    0x117, 0x12a, 0x7, 0xb, 0x2, 0x2, 0x118, 0x119, 0x7, 0xc, 0x2, 0x2, 
    0x119, 0x12a, 0x7, 0xd, 0x2, 0x2, 0x11a, 0x12a, 0x7, 0xe, 0x2, 0x2, 
    0x11b, 0x12a, 0x7, 0x8, 0x2, 0x2, 0x11c, 0x12a, 0x7, 0xf, 0x2, 0x2, 
    0x11d, 0x12a, 0x7, 0x10, 0x2, 0x2, 0x11e, 0x12a, 0x7, 0x11, 0x2, 0x2, 
    0x11f, 0x120, 0x7, 0x12, 0x2, 0x2, 0x120, 0x12a, 0x7, 0xa, 0x2, 0x2, 
    0x121, 0x122, 0x7, 0x13, 0x2, 0x2, 0x122, 0x12a, 0x7, 0xa, 0x2, 0x2, 
    0x123, 0x125, 0x7, 0x14, 0x2, 0x2, 0x124, 0x126, 0x7, 0xd, 0x2, 0x2, 
    0x125, 0x124, 0x3, 0x2, 0x2, 0x2, 0x125, 0x126, 0x3, 0x2, 0x2, 0x2, 
    0x126, 0x12a, 0x3, 0x2, 0x2, 0x2, 0x127, 0x128, 0x7, 0x15, 0x2, 0x2, 
    0x128, 0x12a, 0x7, 0x16, 0x2, 0x2, 0x129, 0x117, 0x3, 0x2, 0x2, 0x2, 
    0x129, 0x118, 0x3, 0x2, 0x2, 0x2, 0x129, 0x11a, 0x3, 0x2, 0x2, 0x2, 
    0x129, 0x11b, 0x3, 0x2, 0x2, 0x2, 0x129, 0x11c, 0x3, 0x2, 0x2, 0x2, 
    0x129, 0x11d, 0x3, 0x2, 0x2, 0x2, 0x129, 0x11e, 0x3, 0x2, 0x2, 0x2, 
    0x129, 0x11f, 0x3, 0x2, 0x2, 0x2, 0x129, 0x121, 0x3, 0x2, 0x2, 0x2, 
    0x129, 0x123, 0x3, 0x2, 0x2, 0x2, 0x129, 0x127, 0x3, 0x2, 0x2, 0x2, 
    0x12a, 0x37, 0x3, 0x2, 0x2, 0x2, 0x12b, 0x12c, 0x7, 0x3c, 0x2, 0x2, 
    0x12c, 0x12e, 0x9, 0x8, 0x2, 0x2, 0x12d, 0x12f, 0x7, 0x43, 0x2, 0x2, 
    0x12e, 0x12d, 0x3, 0x2, 0x2, 0x2, 0x12e, 0x12f, 0x3, 0x2, 0x2, 0x2, 
    0x12f, 0x130, 0x3, 0x2, 0x2, 0x2, 0x130, 0x131, 0x7, 0x3d, 0x2, 0x2, 
    0x131, 0x39, 0x3, 0x2, 0x2, 0x2, 0x132, 0x138, 0x5, 0x18, 0xd, 0x2, 
    0x133, 0x134, 0x7, 0x3c, 0x2, 0x2, 0x134, 0x135, 0x5, 0xc, 0x7, 0x2, 
    0x135, 0x136, 0x7, 0x3d, 0x2, 0x2, 0x136, 0x138, 0x3, 0x2, 0x2, 0x2, 
    0x137, 0x132, 0x3, 0x2, 0x2, 0x2, 0x137, 0x133, 0x3, 0x2, 0x2, 0x2, 
    0x138, 0x3b, 0x3, 0x2, 0x2, 0x2, 0x139, 0x13a, 0x9, 0xf, 0x2, 0x2, 0x13a, 
    0x3d, 0x3, 0x2, 0x2, 0x2, 0x13b, 0x13e, 0x7, 0x43, 0x2, 0x2, 0x13c, 
    0x13e, 0x5, 0x3c, 0x1f, 0x2, 0x13d, 0x13b, 0x3, 0x2, 0x2, 0x2, 0x13d, 
    0x13c, 0x3, 0x2, 0x2, 0x2, 0x13e, 0x3f, 0x3, 0x2, 0x2, 0x2, 0x28, 0x42, 
    0x4a, 0x4e, 0x54, 0x58, 0x5c, 0x61, 0x65, 0x6a, 0x6f, 0x73, 0x75, 0x79, 
    0x89, 0x8e, 0x98, 0xa1, 0xa5, 0xa9, 0xae, 0xb0, 0xb7, 0xbc, 0xc0, 0xc8, 
    0xd4, 0xec, 0xef, 0xf4, 0xfd, 0x105, 0x10f, 0x113, 0x125, 0x129, 0x12e, 
    0x137, 0x13d, 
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
