#include "query/ast.h"

namespace fsg::ql::ast {

const char* to_string(CmpOp op) {
  switch (op) {
    case CmpOp::Lt: return "<";
    case CmpOp::Le: return "<=";
    case CmpOp::Gt: return ">";
    case CmpOp::Ge: return ">=";
    case CmpOp::Eq: return "=";
    case CmpOp::Ne: return "!=";
  }
  return "?";
}

bool compare(double lhs, CmpOp op, double rhs) {
  switch (op) {
    case CmpOp::Lt: return lhs < rhs;
    case CmpOp::Le: return lhs <= rhs;
    case CmpOp::Gt: return lhs > rhs;
    case CmpOp::Ge: return lhs >= rhs;
    case CmpOp::Eq: return lhs == rhs;
    case CmpOp::Ne: return lhs != rhs;
  }
  return false;
}

const char* to_string(Attr a) {
  switch (a) {
    case Attr::Posterior: return "p";
    case Attr::Score: return "score";
    case Attr::Seen: return "seen";
    case Attr::Existence: return "existence";
    case Attr::Points: return "points";
    case Attr::Volume: return "volume";
    case Attr::Height: return "height";
    case Attr::X: return "x";
    case Attr::Y: return "y";
    case Attr::Z: return "z";
    case Attr::Id: return "id";
  }
  return "?";
}

const char* to_string(Side s) {
  switch (s) {
    case Side::Top: return "top";
    case Side::Bottom: return "bottom";
    case Side::Left: return "left";
    case Side::Right: return "right";
  }
  return "?";
}

const char* to_string(Arrow a) {
  switch (a) {
    case Arrow::ChildOf: return "<-";
    case Arrow::DescendantOf: return "<<-";
    case Arrow::ParentOf: return "->";
    case Arrow::AncestorOf: return "->>";
  }
  return "?";
}

const char* to_string(SpatialOp op) {
  switch (op) {
    case SpatialOp::Near: return "near";
    case SpatialOp::On: return "on";
    case SpatialOp::Inside: return "in";
    case SpatialOp::Above: return "above";
    case SpatialOp::Below: return "below";
    case SpatialOp::LeftOf: return "left of";
    case SpatialOp::RightOf: return "right of";
    case SpatialOp::Nearest: return "nearest";
    case SpatialOp::Farthest: return "farthest from";
  }
  return "?";
}

const char* to_string(StatementKind k) {
  switch (k) {
    case StatementKind::Find: return "find";
    case StatementKind::Count: return "count";
    case StatementKind::Explain: return "explain";
    case StatementKind::Show: return "show";
    case StatementKind::Path: return "path";
  }
  return "?";
}

}  // namespace fsg::ql::ast
