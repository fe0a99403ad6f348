// The typed syntax tree of one FSGQL statement (no ANTLR types: the parse
// tree is converted in parse.cpp and dropped). Meanings: docs/query-language.md.
#pragma once

#include "engine/graph.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fsg::ql::ast {

// Where a construct sits in the query text: 1-based line and column (in code
// points), and its length in code points, for caret messages.
struct Span {
  int line{1};
  int column{1};
  int length{1};
};

enum class CmpOp { Lt, Le, Gt, Ge, Eq, Ne };
const char* to_string(CmpOp op);
bool compare(double lhs, CmpOp op, double rhs);

// ---- terms ----------------------------------------------------------------

enum class PatternKind { Any, Similar, Exact, NodeRef };
struct Pattern {
  PatternKind kind{PatternKind::Any};
  std::string text;  // label text (unquoted) or node reference (without '#')
  Span span;
};

// Node attributes usable in `{...}` filters.
enum class Attr { Posterior, Score, Seen, Points, Volume, Height, X, Y, Z, Id, Existence };
const char* to_string(Attr a);
struct AttrFilter {
  Attr attr{Attr::Score};
  CmpOp op{CmpOp::Ge};
  double value{0.0};
  Span span;
};

enum class Side { Top, Bottom, Left, Right };
const char* to_string(Side s);

// One `[...]` selector. Kinds:
//  Reading: index-th in reading order (rows top to bottom, then left to right); negative = from the end.
//  Along:   index-th along `side` ([top] == [1 from top], [rightmost] == [1 from right]).
//  Middle:  the central element(s) on the axis the candidates spread most along.
//  Corner:  leftmost/rightmost column (`horizontal`), then top/bottom (`side`) within it.
//  Group:   keep one column (axis Left) or row (axis Top): index-th (negative from the end) or the middle one.
struct Selector {
  enum class Kind { Reading, Along, Middle, Corner, Group };
  Kind kind{Kind::Reading};
  int index{1};
  Side side{Side::Top};
  Side horizontal{Side::Left};
  bool group_middle{false};
  bool columns{true};  // Group: columns (true) or rows (false)
  std::string text;    // as written, for explain and notes
  Span span;
};

struct PredExpr;

struct Term {
  std::optional<Role> role;
  Pattern pattern;
  std::vector<AttrFilter> attrs;
  std::vector<Selector> selectors;
  std::unique_ptr<PredExpr> predicate;  // null: none
  std::string text;                     // the term as written (without predicates)
  Span span;
};

// ---- chains ---------------------------------------------------------------

// How the left term relates to the right one.
enum class Arrow { ChildOf, DescendantOf, ParentOf, AncestorOf };  // <-  <<-  ->  ->>
const char* to_string(Arrow a);

struct EdgeFilter {
  bool part{true}, remote{true};       // kinds allowed
  std::optional<EdgeStatus> status;    // only this status
  std::optional<std::pair<CmpOp, double>> posterior;  // replaces the default rule
  bool any{false};                     // every edge, whatever its status and posterior
  bool explicit_filter{false};
  std::string text;
  Span span;
};

struct Link {
  Arrow arrow{Arrow::ChildOf};
  EdgeFilter filter;
  Span span;
};

struct Chain {
  std::vector<Term> terms;  // terms.size() == links.size() + 1
  std::vector<Link> links;
  Span span;
  std::string text;
};

// ---- predicates -----------------------------------------------------------

enum class SpatialOp { Near, On, Inside, Above, Below, LeftOf, RightOf, Nearest, Farthest };
const char* to_string(SpatialOp op);

struct Predicate {
  SpatialOp op{SpatialOp::Near};
  std::optional<double> distance;  // metres, when written
  Chain reference;                 // a single term unless parenthesised
  std::string text;
  Span span;
};

struct PredExpr {
  enum class Kind { Atom, And, Or, Not };
  Kind kind{Kind::Atom};
  std::unique_ptr<Predicate> atom;                 // Atom
  std::vector<std::unique_ptr<PredExpr>> operands; // And/Or: >= 2; Not: 1
  Span span;
};

// ---- statements -----------------------------------------------------------

enum class StatementKind { Find, Count, Explain, Show, Path };
const char* to_string(StatementKind k);

// One key of `order by`: a direction (Left: left to right, Right: right to
// left, Top: top to bottom, Bottom: bottom to top), a node attribute, or the
// row's confidence; attributes and confidence ascend unless `desc`.
struct OrderKey {
  enum class Kind { Direction, Attribute, Confidence };
  Kind kind{Kind::Confidence};
  Side from{Side::Left};
  Attr attr{Attr::Score};
  bool descending{false};
  std::string text;  // as written
  Span span;
};

struct Statement {
  StatementKind kind{StatementKind::Find};
  StatementKind explained{StatementKind::Find};  // Explain: what is explained (Find or Count)
  Chain chain;                                   // Find/Count/Explain
  std::optional<Term> answer;                    // `find X of CHAIN`: which term answers
  std::string node_ref;                          // Show/Path
  Span node_ref_span;
  std::optional<std::string> scene;              // `in scene "..."`
  bool all_scenes{false};                        // `in all scenes`
  Span scene_span;
  std::vector<OrderKey> order;                   // `order by ...` (Find/Explain)
  std::string text;                              // the whole statement
};

}  // namespace fsg::ql::ast
