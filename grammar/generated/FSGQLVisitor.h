
// Generated from FSGQL.g4 by ANTLR 4.7.2

#pragma once


#include "antlr4-runtime.h"
#include "FSGQLParser.h"


namespace fsgql {

/**
 * This class defines an abstract visitor for a parse tree
 * produced by FSGQLParser.
 */
class  FSGQLVisitor : public antlr4::tree::AbstractParseTreeVisitor {
public:

  /**
   * Visit parse trees produced by FSGQLParser.
   */
    virtual antlrcpp::Any visitQuery(FSGQLParser::QueryContext *context) = 0;

    virtual antlrcpp::Any visitFindStatement(FSGQLParser::FindStatementContext *context) = 0;

    virtual antlrcpp::Any visitCountStatement(FSGQLParser::CountStatementContext *context) = 0;

    virtual antlrcpp::Any visitExplainStatement(FSGQLParser::ExplainStatementContext *context) = 0;

    virtual antlrcpp::Any visitShowStatement(FSGQLParser::ShowStatementContext *context) = 0;

    virtual antlrcpp::Any visitPathStatement(FSGQLParser::PathStatementContext *context) = 0;

    virtual antlrcpp::Any visitBareStatement(FSGQLParser::BareStatementContext *context) = 0;

    virtual antlrcpp::Any visitAnswer(FSGQLParser::AnswerContext *context) = 0;

    virtual antlrcpp::Any visitSceneClause(FSGQLParser::SceneClauseContext *context) = 0;

    virtual antlrcpp::Any visitOrderClause(FSGQLParser::OrderClauseContext *context) = 0;

    virtual antlrcpp::Any visitDirectionKey(FSGQLParser::DirectionKeyContext *context) = 0;

    virtual antlrcpp::Any visitValueKey(FSGQLParser::ValueKeyContext *context) = 0;

    virtual antlrcpp::Any visitNodeRef(FSGQLParser::NodeRefContext *context) = 0;

    virtual antlrcpp::Any visitChain(FSGQLParser::ChainContext *context) = 0;

    virtual antlrcpp::Any visitLink(FSGQLParser::LinkContext *context) = 0;

    virtual antlrcpp::Any visitArrow(FSGQLParser::ArrowContext *context) = 0;

    virtual antlrcpp::Any visitEdgeFilter(FSGQLParser::EdgeFilterContext *context) = 0;

    virtual antlrcpp::Any visitEdgeCond(FSGQLParser::EdgeCondContext *context) = 0;

    virtual antlrcpp::Any visitChainTerm(FSGQLParser::ChainTermContext *context) = 0;

    virtual antlrcpp::Any visitTerm(FSGQLParser::TermContext *context) = 0;

    virtual antlrcpp::Any visitPattern(FSGQLParser::PatternContext *context) = 0;

    virtual antlrcpp::Any visitLabelWord(FSGQLParser::LabelWordContext *context) = 0;

    virtual antlrcpp::Any visitAttrFilter(FSGQLParser::AttrFilterContext *context) = 0;

    virtual antlrcpp::Any visitAttrCond(FSGQLParser::AttrCondContext *context) = 0;

    virtual antlrcpp::Any visitCmpOp(FSGQLParser::CmpOpContext *context) = 0;

    virtual antlrcpp::Any visitSignedNumber(FSGQLParser::SignedNumberContext *context) = 0;

    virtual antlrcpp::Any visitSelector(FSGQLParser::SelectorContext *context) = 0;

    virtual antlrcpp::Any visitIndexSelector(FSGQLParser::IndexSelectorContext *context) = 0;

    virtual antlrcpp::Any visitExtremeSelector(FSGQLParser::ExtremeSelectorContext *context) = 0;

    virtual antlrcpp::Any visitFromSelector(FSGQLParser::FromSelectorContext *context) = 0;

    virtual antlrcpp::Any visitCornerSelector(FSGQLParser::CornerSelectorContext *context) = 0;

    virtual antlrcpp::Any visitNamedColumnSelector(FSGQLParser::NamedColumnSelectorContext *context) = 0;

    virtual antlrcpp::Any visitColumnSelector(FSGQLParser::ColumnSelectorContext *context) = 0;

    virtual antlrcpp::Any visitNamedRowSelector(FSGQLParser::NamedRowSelectorContext *context) = 0;

    virtual antlrcpp::Any visitRowSelector(FSGQLParser::RowSelectorContext *context) = 0;

    virtual antlrcpp::Any visitIndex(FSGQLParser::IndexContext *context) = 0;

    virtual antlrcpp::Any visitPredicates(FSGQLParser::PredicatesContext *context) = 0;

    virtual antlrcpp::Any visitPredOr(FSGQLParser::PredOrContext *context) = 0;

    virtual antlrcpp::Any visitPredAnd(FSGQLParser::PredAndContext *context) = 0;

    virtual antlrcpp::Any visitPredNot(FSGQLParser::PredNotContext *context) = 0;

    virtual antlrcpp::Any visitPredicate(FSGQLParser::PredicateContext *context) = 0;

    virtual antlrcpp::Any visitSpatialOp(FSGQLParser::SpatialOpContext *context) = 0;

    virtual antlrcpp::Any visitDistance(FSGQLParser::DistanceContext *context) = 0;

    virtual antlrcpp::Any visitReference(FSGQLParser::ReferenceContext *context) = 0;

    virtual antlrcpp::Any visitSoftKeyword(FSGQLParser::SoftKeywordContext *context) = 0;

    virtual antlrcpp::Any visitAnyWord(FSGQLParser::AnyWordContext *context) = 0;


};

}  // namespace fsgql
