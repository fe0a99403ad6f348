// ANTLR parse tree -> typed AST, with throwing error listeners.
#include "query/parse.h"

#include "query/errors.h"

#include "FSGQLLexer.h"
#include "FSGQLParser.h"
#include "antlr4-runtime.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <set>

namespace fsg::ql {
namespace {

using fsgql::FSGQLLexer;
using fsgql::FSGQLParser;
using P = FSGQLParser;

const std::vector<std::string>& predicate_words() {
  static const std::vector<std::string> w = {"near", "next", "on", "in", "inside", "above", "below",
                                             "left", "right", "nearest", "farthest"};
  return w;
}
const std::vector<std::string>& statement_words() {
  static const std::vector<std::string> w = {"find", "count", "explain", "show", "path"};
  return w;
}

// How a token type is named in "expected ..." lists.
const antlr4::dfa::Vocabulary& vocabulary() {
  static antlr4::ANTLRInputStream empty("");
  static FSGQLLexer lexer(&empty);
  return lexer.getVocabulary();
}

std::string display_name(size_t type) {
  switch (type) {
    case P::ID: return "a label";
    case P::STRING: return "a quoted label";
    case P::INT: return "a number";
    case P::FLOAT: return "a number";
    case P::ORDINAL: return "an ordinal";
    case P::NODEREF: return "a node reference";
    case P::LARROW: return "'<-'";
    case P::LLARROW: return "'<<-'";
    case P::RARROW: return "'->'";
    case P::RRARROW: return "'->>'";
    case antlr4::Token::EOF: return "end of query";
    default: break;
  }
  const std::string lit = vocabulary().getLiteralName(type);
  if (!lit.empty()) return lit;
  std::string sym = vocabulary().getSymbolicName(type);
  std::transform(sym.begin(), sym.end(), sym.begin(), [](unsigned char c) { return std::tolower(c); });
  return "'" + sym + "'";
}

std::string token_text(const antlr4::Token* t) {
  if (t->getType() == antlr4::Token::EOF) return "end of query";
  return "'" + t->getText() + "'";
}

ast::Span token_span(const antlr4::Token* t) {
  ast::Span s;
  s.line = static_cast<int>(t->getLine());
  s.column = static_cast<int>(t->getCharPositionInLine()) + 1;
  if (t->getType() == antlr4::Token::EOF || t->getStopIndex() < t->getStartIndex())
    s.length = 1;
  else
    s.length = static_cast<int>(t->getStopIndex() - t->getStartIndex() + 1);
  return s;
}

class LexerErrors : public antlr4::BaseErrorListener {
 public:
  explicit LexerErrors(const std::string& q) : query_(q) {}
  void syntaxError(antlr4::Recognizer*, antlr4::Token*, size_t line, size_t col, const std::string& msg,
                   std::exception_ptr) override {
    std::string what = msg;
    const auto at = msg.find("at: '");
    std::string ch = at == std::string::npos ? "" : msg.substr(at + 5);
    if (!ch.empty() && ch.back() == '\'') ch.pop_back();
    ast::Span s{static_cast<int>(line), static_cast<int>(col) + 1, 1};
    std::string hint;
    if (!ch.empty() && (ch[0] == '"' || ch[0] == '\''))
      what = "unterminated quoted label", hint = "close it with " + std::string(1, ch[0]);
    else if (!ch.empty() && ch[0] == '#')
      what = "empty node reference", hint = "write #ID or #EXTERNAL-ID";
    else
      what = "unexpected character '" + ch.substr(0, 1 + (ch.size() > 1 && (ch[0] & 0x80) ? 3 : 0)) + "'";
    throw QueryError(QueryError::Kind::Lexical, what, s, query_, hint);
  }

 private:
  const std::string& query_;
};

class ParserErrors : public antlr4::BaseErrorListener {
 public:
  ParserErrors(const std::string& q, antlr4::TokenStream& tokens) : query_(q), tokens_(tokens) {}
  void syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* bad, size_t, size_t, const std::string&,
                   std::exception_ptr) override {
    auto* parser = static_cast<antlr4::Parser*>(recognizer);
    // "fnd handle": the first word is a misspelt statement keyword.
    if (bad->getTokenIndex() == 1) {
      const antlr4::Token* first = tokens_.get(0);
      if (first->getType() == P::ID) {
        const std::string k = closest_word(first->getText(), statement_words());
        if (!k.empty())
          throw QueryError(QueryError::Kind::Syntax, "unknown statement '" + first->getText() + "'",
                           token_span(first), query_, "did you mean '" + k + "'?");
      }
    }
    std::string message, hint;
    const size_t ty = bad->getType();
    const bool predicate_word = ty == P::NEAR || ty == P::NEXT || ty == P::ON || ty == P::IN || ty == P::INSIDE ||
                                ty == P::ABOVE || ty == P::BELOW || ty == P::LEFT || ty == P::RIGHT ||
                                ty == P::NEAREST || ty == P::FARTHEST;
    if (predicate_word && bad->getTokenIndex() > 0) {
      const size_t prev = tokens_.get(bad->getTokenIndex() - 1)->getType();
      if (prev == P::ID || prev == P::STRING || prev == P::RBRACK || prev == P::RBRACE || prev == P::STAR ||
          prev == P::NODEREF) {
        message = "unexpected predicate '" + bad->getText() + "': a predicate's reference is a single term";
        hint = "join predicates with 'and', or parenthesise the reference: near (a " + bad->getText() + " b)";
      }
    }
    if (message.empty() && bad->getType() == P::ID) {
      const std::string word = bad->getText();
      const std::string pred = closest_word(word, predicate_words());
      const std::string any = closest_word(word, keywords());
      const bool after_term = bad->getTokenIndex() > 0 && [&] {
        const size_t prev = tokens_.get(bad->getTokenIndex() - 1)->getType();
        return prev == P::ID || prev == P::STRING || prev == P::RBRACK || prev == P::RBRACE || prev == P::STAR ||
               prev == P::NODEREF || prev == P::RPAREN;
      }();
      if (after_term && !pred.empty()) {
        message = "unknown predicate '" + word + "'";
        hint = "did you mean '" + pred + "'?";
      } else if (!any.empty()) {
        message = "unknown word '" + word + "'";
        hint = "did you mean '" + any + "'?";
      } else if (after_term) {
        message = "unexpected word '" + word + "' after a term";
        hint = "quote labels of several words: \"ceiling light\"";
      }
    }
    if (message.empty()) {
      message = bad->getType() == antlr4::Token::EOF ? "unexpected end of query" : "unexpected " + token_text(bad);
      std::set<std::string> names;
      try {
        const antlr4::misc::IntervalSet expected = parser->getExpectedTokens();
        for (size_t t : expected.toList()) names.insert(display_name(t));
      } catch (...) {  // the expected set is only a courtesy
      }
      if (names.count("a label")) {  // keywords that may be labels are not worth listing then
        for (auto it = names.begin(); it != names.end();) it = (it->front() == '\'' && std::isalpha(static_cast<unsigned char>((*it)[1]))) ? names.erase(it) : std::next(it);
        names.erase("a quoted label"), names.erase("a node reference");
        names.erase("'*'"), names.erase("'='");
        names.erase("a label");
        names.insert("a term");
      }
      if (!names.empty() && names.size() <= 8) {
        std::string list;
        std::size_t i = 0;
        for (const std::string& n : names) {
          list += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ")) + n;
          ++i;
        }
        hint = "expected " + list;
      }
    }
    throw QueryError(QueryError::Kind::Syntax, message, token_span(bad), query_, hint);
  }

 private:
  const std::string& query_;
  antlr4::TokenStream& tokens_;
};

// ---- parse tree -> AST ---------------------------------------------------------

class Builder {
 public:
  Builder(const std::string& q, antlr4::CharStream& input) : query_(q), input_(input) {}

  ast::Statement statement(P::StatementContext* ctx) {
    ast::Statement st;
    st.text = query_;
    P::ChainContext* chain = nullptr;
    P::AnswerContext* answer = nullptr;
    P::SceneClauseContext* scene = nullptr;
    P::OrderClauseContext* order = nullptr;
    if (auto* c = dynamic_cast<P::FindStatementContext*>(ctx)) {
      st.kind = ast::StatementKind::Find, chain = c->chain(), answer = c->answer(), scene = c->sceneClause();
      order = c->orderClause();
    } else if (auto* c = dynamic_cast<P::BareStatementContext*>(ctx)) {
      st.kind = ast::StatementKind::Find, chain = c->chain(), scene = c->sceneClause(), order = c->orderClause();
    } else if (auto* c = dynamic_cast<P::CountStatementContext*>(ctx)) {
      st.kind = ast::StatementKind::Count, chain = c->chain(), answer = c->answer(), scene = c->sceneClause();
    } else if (auto* c = dynamic_cast<P::ExplainStatementContext*>(ctx)) {
      st.kind = ast::StatementKind::Explain, chain = c->chain(), answer = c->answer(), scene = c->sceneClause();
      st.explained = c->COUNT() ? ast::StatementKind::Count : ast::StatementKind::Find;
      order = c->orderClause();
      if (order && c->COUNT())
        fail("a count has no order", span(order), "leave out 'order by', or explain find");
    } else if (auto* c = dynamic_cast<P::ShowStatementContext*>(ctx)) {
      st.kind = ast::StatementKind::Show, scene = c->sceneClause();
      node_ref(c->nodeRef(), st);
    } else if (auto* c = dynamic_cast<P::PathStatementContext*>(ctx)) {
      st.kind = ast::StatementKind::Path, scene = c->sceneClause();
      node_ref(c->nodeRef(), st);
    }
    if (chain) st.chain = build_chain(chain);
    if (answer) {
      ast::Term t;
      t.role = role(answer->ID() ? answer->ID()->getSymbol() : nullptr);
      t.pattern = pattern(answer->pattern());
      t.text = text(answer);
      t.span = span(answer);
      st.answer = std::move(t);
    }
    if (order)
      for (P::OrderKeyContext* k : order->orderKey()) st.order.push_back(order_key(k));
    if (scene && scene->ALL()) {
      st.all_scenes = true;
      st.scene_span = span(scene);
    } else if (scene) {
      antlr4::Token* tok = scene->STRING() ? scene->STRING()->getSymbol()
                           : scene->ID()   ? scene->ID()->getSymbol()
                                           : scene->INT()->getSymbol();
      st.scene = scene->STRING() ? unquote(tok->getText()) : tok->getText();
      st.scene_span = token_span(tok);
    }
    return st;
  }

 private:
  std::string text(antlr4::ParserRuleContext* ctx) const {
    if (!ctx->start || !ctx->stop || ctx->stop->getStopIndex() < ctx->start->getStartIndex()) return "";
    return input_.getText(antlr4::misc::Interval(ctx->start->getStartIndex(), ctx->stop->getStopIndex()));
  }
  ast::Span span(antlr4::ParserRuleContext* ctx) const {
    ast::Span s = token_span(ctx->start);
    if (ctx->stop && ctx->stop->getLine() == ctx->start->getLine() &&
        ctx->stop->getStopIndex() >= ctx->start->getStartIndex())
      s.length = static_cast<int>(ctx->stop->getStopIndex() - ctx->start->getStartIndex() + 1);
    return s;
  }
  [[noreturn]] void fail(const std::string& message, const ast::Span& s, const std::string& hint = "") const {
    throw QueryError(QueryError::Kind::Semantic, message, s, query_, hint);
  }

  static std::string unquote(const std::string& s) {
    std::string out;
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
      if (s[i] == '\\' && i + 2 < s.size()) ++i;
      out += s[i];
    }
    return out;
  }

  void node_ref(P::NodeRefContext* c, ast::Statement& st) {
    antlr4::Token* tok = c->NODEREF() ? c->NODEREF()->getSymbol()
                         : c->INT()   ? c->INT()->getSymbol()
                                      : c->STRING()->getSymbol();
    std::string t = tok->getText();
    if (c->NODEREF()) t = t.substr(1);
    if (c->STRING()) t = unquote(t);
    st.node_ref = t;
    st.node_ref_span = token_span(tok);
  }

  double number(antlr4::Token* tok, bool negative) const {
    double v = 0;
    try {
      v = std::stod(tok->getText());
    } catch (const std::exception&) {
      fail("number '" + tok->getText() + "' is out of range", token_span(tok));
    }
    if (!std::isfinite(v)) fail("number '" + tok->getText() + "' is out of range", token_span(tok));
    return negative ? -v : v;
  }
  double signed_number(P::SignedNumberContext* c) const {
    return number(c->INT() ? c->INT()->getSymbol() : c->FLOAT()->getSymbol(), c->MINUS() != nullptr);
  }
  static ast::CmpOp cmp(P::CmpOpContext* c) {
    if (c->LT()) return ast::CmpOp::Lt;
    if (c->LE()) return ast::CmpOp::Le;
    if (c->GT()) return ast::CmpOp::Gt;
    if (c->GE()) return ast::CmpOp::Ge;
    if (c->NE()) return ast::CmpOp::Ne;
    return ast::CmpOp::Eq;
  }

  std::optional<Role> role(antlr4::Token* tok) const {
    if (!tok) return std::nullopt;
    std::string r = tok->getText();
    std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return std::tolower(c); });
    if (r == "object" || r == "o") return Role::Object;
    if (r == "carrier" || r == "c") return Role::Carrier;
    if (r == "unit" || r == "u") return Role::Unit;
    const std::string k = closest_word(r, {"object", "carrier", "unit"});
    fail("unknown role '" + tok->getText() + "'", token_span(tok),
         k.empty() ? "roles are object, carrier and unit" : "did you mean '" + k + "'?");
  }

  ast::Pattern pattern(P::PatternContext* c) const {
    ast::Pattern p;
    p.span = span(c);
    if (c->STAR()) {
      p.kind = ast::PatternKind::Any, p.text = "*";
    } else if (c->NODEREF()) {
      p.kind = ast::PatternKind::NodeRef, p.text = c->NODEREF()->getText().substr(1);
    } else {
      p.kind = c->EQ() ? ast::PatternKind::Exact : ast::PatternKind::Similar;
      p.text = c->STRING() ? unquote(c->STRING()->getText()) : text(c->labelWord());
      if (p.text.empty()) fail("empty label", p.span, "write a label, or * for any");
    }
    return p;
  }

  ast::Term term(P::TermContext* c) {
    ast::Term t;
    t.span = span(c);
    t.text = text(c);
    t.role = role(c->ID() ? c->ID()->getSymbol() : nullptr);
    t.pattern = pattern(c->pattern());
    for (antlr4::tree::ParseTree* child : c->children) {
      if (auto* a = dynamic_cast<P::AttrFilterContext*>(child)) {
        for (P::AttrCondContext* cond : a->attrCond()) t.attrs.push_back(attr(cond));
      } else if (auto* s = dynamic_cast<P::SelectorContext*>(child)) {
        t.selectors.push_back(selector(s));
      }
    }
    return t;
  }

  static ast::Side side_of(antlr4::Token* t) {
    switch (t->getType()) {
      case P::RIGHT: return ast::Side::Right;
      case P::TOP: return ast::Side::Top;
      case P::BOTTOM: return ast::Side::Bottom;
      default: return ast::Side::Left;
    }
  }
  static ast::Side opposite(ast::Side s) {
    switch (s) {
      case ast::Side::Left: return ast::Side::Right;
      case ast::Side::Right: return ast::Side::Left;
      case ast::Side::Top: return ast::Side::Bottom;
      case ast::Side::Bottom: return ast::Side::Top;
    }
    return ast::Side::Left;
  }

  ast::OrderKey order_key(P::OrderKeyContext* c) const {
    ast::OrderKey k;
    k.span = span(c);
    k.text = text(c);
    if (auto* d = dynamic_cast<P::DirectionKeyContext*>(c)) {
      k.kind = ast::OrderKey::Kind::Direction;
      k.from = side_of(d->from);
      if (d->to && side_of(d->to) != opposite(k.from))
        fail("'" + k.text + "' is not a direction", k.span,
             "order by left to right, right to left, top to bottom or bottom to top");
      return k;
    }
    auto* v = static_cast<P::ValueKeyContext*>(c);
    k.descending = v->dir && v->dir->getType() == P::DESC;
    std::string name = text(v->anyWord());
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (name == "confidence" || name == "conf" || name == "probability") {
      k.kind = ast::OrderKey::Kind::Confidence;
      return k;
    }
    if (const auto a = attribute_named(name)) {
      k.kind = ast::OrderKey::Kind::Attribute, k.attr = *a;
      return k;
    }
    std::vector<std::string> all = {"left", "right", "top", "bottom", "confidence", "probability"};
    for (const auto& kv : attribute_names()) all.push_back(kv.first);
    const std::string near = closest_word(name, all);
    fail("unknown order '" + text(v->anyWord()) + "'", span(v->anyWord()),
         near.empty() ? "order by a direction (left, right, top, bottom), confidence or an attribute (p, score, seen, "
                        "points, volume, height, x, y, z, id, existence)"
                      : "did you mean '" + near + "'?");
  }

  static const std::vector<std::pair<std::string, ast::Attr>>& attribute_names() {
    static const std::vector<std::pair<std::string, ast::Attr>> names = {
        {"p", ast::Attr::Posterior},   {"posterior", ast::Attr::Posterior}, {"score", ast::Attr::Score},
        {"seen", ast::Attr::Seen},     {"observations", ast::Attr::Seen},   {"points", ast::Attr::Points},
        {"volume", ast::Attr::Volume}, {"height", ast::Attr::Height},       {"x", ast::Attr::X},
        {"y", ast::Attr::Y},           {"z", ast::Attr::Z},                 {"id", ast::Attr::Id},
        {"existence", ast::Attr::Existence}, {"exists", ast::Attr::Existence}};
    return names;
  }
  static std::optional<ast::Attr> attribute_named(const std::string& lower) {
    for (const auto& [n, a] : attribute_names())
      if (n == lower) return a;
    return std::nullopt;
  }

  ast::AttrFilter attr(P::AttrCondContext* c) const {
    const auto& names = attribute_names();
    ast::AttrFilter f;
    f.span = span(c);
    std::string name = text(c->anyWord());
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return std::tolower(ch); });
    bool found = false;
    for (const auto& [n, a] : names)
      if (n == name) f.attr = a, found = true;
    if (!found) {
      std::vector<std::string> all;
      for (const auto& kv : names) all.push_back(kv.first);
      const std::string k = closest_word(name, all);
      fail("unknown attribute '" + text(c->anyWord()) + "'", span(c->anyWord()),
           k.empty() ? "attributes: p, score, seen, points, volume, height, x, y, z, id" : "did you mean '" + k + "'?");
    }
    f.op = cmp(c->cmpOp());
    f.value = signed_number(c->signedNumber());
    return f;
  }

  int index(P::IndexContext* c) const {
    if (c->LAST()) return -1;
    antlr4::Token* tok = c->INT() ? c->INT()->getSymbol() : c->ORDINAL()->getSymbol();
    std::string digits = tok->getText();
    while (!digits.empty() && !std::isdigit(static_cast<unsigned char>(digits.back()))) digits.pop_back();
    if (digits.size() > 6) fail("position " + tok->getText() + " is too large", token_span(tok));
    const int k = std::stoi(digits);
    if (k == 0) fail("positions are 1-based: [0] selects nothing", span(c), "use [1] for the first");
    return c->MINUS() ? -k : k;
  }

  ast::Selector selector(P::SelectorContext* c) {
    ast::Selector s;
    s.span = span(c);
    s.text = text(c);
    P::SelectorBodyContext* b = c->selectorBody();
    auto side_of = [](antlr4::Token* t) {
      switch (t->getType()) {
        case P::TOP: return ast::Side::Top;
        case P::BOTTOM: return ast::Side::Bottom;
        case P::LEFT: case P::LEFTMOST: return ast::Side::Left;
        default: return ast::Side::Right;
      }
    };
    if (auto* x = dynamic_cast<P::IndexSelectorContext*>(b)) {
      s.kind = ast::Selector::Kind::Reading, s.index = index(x->index());
    } else if (auto* x = dynamic_cast<P::ExtremeSelectorContext*>(b)) {
      antlr4::Token* t = x->start;
      if (t->getType() == P::MIDDLE) {
        s.kind = ast::Selector::Kind::Middle;
      } else if (t->getType() == P::FIRST) {
        s.kind = ast::Selector::Kind::Reading, s.index = 1;
      } else {
        s.kind = ast::Selector::Kind::Along, s.index = 1, s.side = side_of(t);
      }
    } else if (auto* x = dynamic_cast<P::FromSelectorContext*>(b)) {
      s.kind = ast::Selector::Kind::Along, s.index = index(x->index()), s.side = side_of(x->side);
    } else if (auto* x = dynamic_cast<P::CornerSelectorContext*>(b)) {
      s.kind = ast::Selector::Kind::Corner, s.side = side_of(x->vert), s.horizontal = side_of(x->horiz);
    } else if (auto* x = dynamic_cast<P::NamedColumnSelectorContext*>(b)) {
      s.kind = ast::Selector::Kind::Group, s.columns = true;
      s.group_middle = x->which->getType() == P::MIDDLE;
      s.index = x->which->getType() == P::RIGHT ? -1 : 1;
    } else if (auto* x = dynamic_cast<P::ColumnSelectorContext*>(b)) {
      s.kind = ast::Selector::Kind::Group, s.columns = true, s.index = index(x->index());
    } else if (auto* x = dynamic_cast<P::NamedRowSelectorContext*>(b)) {
      s.kind = ast::Selector::Kind::Group, s.columns = false;
      s.group_middle = x->which->getType() == P::MIDDLE;
      s.index = x->which->getType() == P::BOTTOM ? -1 : 1;
    } else if (auto* x = dynamic_cast<P::RowSelectorContext*>(b)) {
      s.kind = ast::Selector::Kind::Group, s.columns = false, s.index = index(x->index());
    }
    return s;
  }

  ast::EdgeFilter edge_filter(P::EdgeFilterContext* c) const {
    ast::EdgeFilter f;
    f.explicit_filter = true;
    f.text = text(c);
    f.span = span(c);
    bool kind_seen = false;
    for (P::EdgeCondContext* e : c->edgeCond()) {
      std::string w = text(e->anyWord());
      std::transform(w.begin(), w.end(), w.begin(), [](unsigned char ch) { return std::tolower(ch); });
      const bool has_cmp = e->cmpOp() != nullptr;
      if (has_cmp && (w == "p" || w == "posterior")) {
        f.posterior = std::make_pair(cmp(e->cmpOp()), signed_number(e->signedNumber()));
      } else if (!has_cmp && (w == "part" || w == "remote")) {
        if (!kind_seen) f.part = f.remote = false, kind_seen = true;
        (w == "part" ? f.part : f.remote) = true;
      } else if (!has_cmp && w == "confirmed") {
        f.status = EdgeStatus::Confirmed;
      } else if (!has_cmp && w == "provisional") {
        f.status = EdgeStatus::Provisional;
      } else if (!has_cmp && w == "any") {
        f.any = true;
      } else {
        const std::string k =
            closest_word(w, has_cmp ? std::vector<std::string>{"p"}
                                    : std::vector<std::string>{"part", "remote", "confirmed", "provisional", "any"});
        fail("unknown edge filter '" + text(e) + "'", span(e),
             k.empty() ? "edge filters: part, remote, confirmed, provisional, any, p >= X" : "did you mean '" + k + "'?");
      }
    }
    return f;
  }

  ast::Chain build_chain(P::ChainContext* c) {
    ast::Chain ch;
    ch.span = span(c);
    ch.text = text(c);
    for (P::ChainTermContext* ct : c->chainTerm()) {
      ast::Term t = term(ct->term());
      if (ct->predicates()) t.predicate = pred_or(ct->predicates()->predOr());
      ch.terms.push_back(std::move(t));
    }
    for (P::LinkContext* l : c->link()) {
      ast::Link link;
      link.span = span(l);
      P::ArrowContext* a = l->arrow();
      link.arrow = a->LARROW()    ? ast::Arrow::ChildOf
                   : a->LLARROW() ? ast::Arrow::DescendantOf
                   : a->RARROW()  ? ast::Arrow::ParentOf
                                  : ast::Arrow::AncestorOf;
      if (l->edgeFilter()) link.filter = edge_filter(l->edgeFilter());
      ch.links.push_back(std::move(link));
    }
    return ch;
  }

  std::unique_ptr<ast::PredExpr> pred_or(P::PredOrContext* c) {
    if (c->predAnd().size() == 1) return pred_and(c->predAnd(0));
    auto e = std::make_unique<ast::PredExpr>();
    e->kind = ast::PredExpr::Kind::Or, e->span = span(c);
    for (P::PredAndContext* a : c->predAnd()) e->operands.push_back(pred_and(a));
    return e;
  }
  std::unique_ptr<ast::PredExpr> pred_and(P::PredAndContext* c) {
    if (c->predNot().size() == 1) return pred_not(c->predNot(0));
    auto e = std::make_unique<ast::PredExpr>();
    e->kind = ast::PredExpr::Kind::And, e->span = span(c);
    for (P::PredNotContext* a : c->predNot()) e->operands.push_back(pred_not(a));
    return e;
  }
  std::unique_ptr<ast::PredExpr> pred_not(P::PredNotContext* c) {
    if (c->NOT()) {
      auto e = std::make_unique<ast::PredExpr>();
      e->kind = ast::PredExpr::Kind::Not, e->span = span(c);
      e->operands.push_back(pred_not(c->predNot()));
      return e;
    }
    if (c->predOr()) return pred_or(c->predOr());
    auto e = std::make_unique<ast::PredExpr>();
    e->kind = ast::PredExpr::Kind::Atom, e->span = span(c);
    e->atom = predicate(c->predicate());
    return e;
  }

  std::unique_ptr<ast::Predicate> predicate(P::PredicateContext* c) {
    auto p = std::make_unique<ast::Predicate>();
    p->span = span(c);
    p->text = text(c);
    P::SpatialOpContext* op = c->spatialOp();
    if (op->NEAR() || op->NEXT()) p->op = ast::SpatialOp::Near;
    else if (op->ON()) p->op = ast::SpatialOp::On;
    else if (op->IN() || op->INSIDE()) p->op = ast::SpatialOp::Inside;
    else if (op->ABOVE()) p->op = ast::SpatialOp::Above;
    else if (op->BELOW()) p->op = ast::SpatialOp::Below;
    else if (op->LEFT()) p->op = ast::SpatialOp::LeftOf;
    else if (op->RIGHT()) p->op = ast::SpatialOp::RightOf;
    else if (op->NEAREST()) p->op = ast::SpatialOp::Nearest;
    else p->op = ast::SpatialOp::Farthest;
    if (P::DistanceContext* d = c->distance()) {
      double v = number(d->INT() ? d->INT()->getSymbol() : d->FLOAT()->getSymbol(), false);
      if (d->unit) {
        const std::string u = d->unit->getText();
        if (u == "m") {
        } else if (u == "cm") {
          v *= 0.01;
        } else if (u == "mm") {
          v *= 0.001;
        } else {
          const std::string k = closest_word(u, {"m", "cm", "mm"});
          fail("unknown unit '" + u + "'", token_span(d->unit), "units are m, cm and mm");
        }
      }
      p->distance = v;
    }
    P::ReferenceContext* r = c->reference();
    if (r->chain()) {
      p->reference = build_chain(r->chain());
    } else {
      p->reference.terms.push_back(term(r->term()));
      p->reference.span = span(r);
      p->reference.text = text(r);
    }
    return p;
  }

  const std::string& query_;
  antlr4::CharStream& input_;
};

}  // namespace

const std::vector<std::string>& keywords() {
  static const std::vector<std::string> k = [] {
    std::vector<std::string> out;
    for (size_t t = 1; t <= vocabulary().getMaxTokenType(); ++t) {
      if (t == P::LLARROW) break;  // keywords come first in the grammar
      std::string s = vocabulary().getSymbolicName(t);
      std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
      out.push_back(s);
    }
    return out;
  }();
  return k;
}

// Position of the first byte that is not valid UTF-8 (ANTLR's decoder would throw).
std::optional<ast::Span> invalid_utf8(const std::string& s) {
  int line = 1, col = 1;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > s.size()) return ast::Span{line, col, 1};
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return ast::Span{line, col, 1};
    if ((n == 2 && c < 0xC2) || (n == 3 && c == 0xE0 && static_cast<unsigned char>(s[i + 1]) < 0xA0) ||
        (n == 3 && c == 0xED && static_cast<unsigned char>(s[i + 1]) >= 0xA0) ||
        (n == 4 && (c > 0xF4 || (c == 0xF0 && static_cast<unsigned char>(s[i + 1]) < 0x90) ||
                    (c == 0xF4 && static_cast<unsigned char>(s[i + 1]) >= 0x90))))
      return ast::Span{line, col, 1};
    if (c == '\n') ++line, col = 1;
    else ++col;
    i += n;
  }
  return std::nullopt;
}

ast::Statement parse_statement(const std::string& text) {
  if (text.size() > 100000) throw QueryError(QueryError::Kind::Syntax, "query too long (over 100000 bytes)");
  if (auto bad = invalid_utf8(text))
    throw QueryError(QueryError::Kind::Lexical, "invalid UTF-8", *bad, text, "queries are UTF-8 text");
  antlr4::ANTLRInputStream input(text);
  FSGQLLexer lexer(&input);
  LexerErrors lexer_errors(text);
  lexer.removeErrorListeners();
  lexer.addErrorListener(&lexer_errors);
  antlr4::CommonTokenStream tokens(&lexer);
  tokens.fill();
  // Bound the parser's recursion: deeply nested input is refused, not a stack overflow.
  int depth = 0, nots = 0;
  for (antlr4::Token* t : tokens.getTokens()) {
    const size_t ty = t->getType();
    depth += (ty == P::LPAREN) - (ty == P::RPAREN);
    nots = ty == P::NOT ? nots + 1 : 0;
    if (depth > 32 || nots > 32)
      throw QueryError(QueryError::Kind::Syntax, "query nested too deeply (more than 32 levels)", token_span(t),
                       text);
  }
  FSGQLParser parser(&tokens);
  ParserErrors parser_errors(text, tokens);
  parser.removeErrorListeners();
  parser.addErrorListener(&parser_errors);
  try {
    P::QueryContext* tree = parser.query();
    Builder builder(text, input);
    return builder.statement(tree->statement());
  } catch (const QueryError&) {
    throw;
  } catch (const std::exception& e) {  // the ANTLR runtime's own exceptions, should any escape
    throw QueryError(QueryError::Kind::Syntax, std::string("cannot parse the query: ") + e.what());
  }
}

}  // namespace fsg::ql
