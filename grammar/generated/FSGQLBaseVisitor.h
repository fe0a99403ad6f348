
// Generated from FSGQL.g4 by ANTLR 4.7.2

#pragma once


#include "antlr4-runtime.h"
#include "FSGQLVisitor.h"


namespace fsgql {

/**
 * This class provides an empty implementation of FSGQLVisitor, which can be
 * extended to create a visitor which only needs to handle a subset of the available methods.
 */
class  FSGQLBaseVisitor : public FSGQLVisitor {
public:

  virtual antlrcpp::Any visitQuery(FSGQLParser::QueryContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitFindStatement(FSGQLParser::FindStatementContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitCountStatement(FSGQLParser::CountStatementContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitExplainStatement(FSGQLParser::ExplainStatementContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitShowStatement(FSGQLParser::ShowStatementContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitPathStatement(FSGQLParser::PathStatementContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitBareStatement(FSGQLParser::BareStatementContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitAnswer(FSGQLParser::AnswerContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitSceneClause(FSGQLParser::SceneClauseContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitOrderClause(FSGQLParser::OrderClauseContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitDirectionKey(FSGQLParser::DirectionKeyContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitValueKey(FSGQLParser::ValueKeyContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitNodeRef(FSGQLParser::NodeRefContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitChain(FSGQLParser::ChainContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitLink(FSGQLParser::LinkContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitArrow(FSGQLParser::ArrowContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitEdgeFilter(FSGQLParser::EdgeFilterContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitEdgeCond(FSGQLParser::EdgeCondContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitChainTerm(FSGQLParser::ChainTermContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitTerm(FSGQLParser::TermContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitPattern(FSGQLParser::PatternContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitLabelWord(FSGQLParser::LabelWordContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitAttrFilter(FSGQLParser::AttrFilterContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitAttrCond(FSGQLParser::AttrCondContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitCmpOp(FSGQLParser::CmpOpContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitSignedNumber(FSGQLParser::SignedNumberContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitSelector(FSGQLParser::SelectorContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitIndexSelector(FSGQLParser::IndexSelectorContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitExtremeSelector(FSGQLParser::ExtremeSelectorContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitFromSelector(FSGQLParser::FromSelectorContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitCornerSelector(FSGQLParser::CornerSelectorContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitNamedColumnSelector(FSGQLParser::NamedColumnSelectorContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitColumnSelector(FSGQLParser::ColumnSelectorContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitNamedRowSelector(FSGQLParser::NamedRowSelectorContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitRowSelector(FSGQLParser::RowSelectorContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitIndex(FSGQLParser::IndexContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitPredicates(FSGQLParser::PredicatesContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitPredOr(FSGQLParser::PredOrContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitPredAnd(FSGQLParser::PredAndContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitPredNot(FSGQLParser::PredNotContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitPredicate(FSGQLParser::PredicateContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitSpatialOp(FSGQLParser::SpatialOpContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitDistance(FSGQLParser::DistanceContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitReference(FSGQLParser::ReferenceContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitSoftKeyword(FSGQLParser::SoftKeywordContext *ctx) override {
    return visitChildren(ctx);
  }

  virtual antlrcpp::Any visitAnyWord(FSGQLParser::AnyWordContext *ctx) override {
    return visitChildren(ctx);
  }


};

}  // namespace fsgql
