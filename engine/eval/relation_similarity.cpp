#include "engine/eval/relation_similarity.h"

#include <cctype>
#include <set>

namespace fsg::eval {
namespace {

std::set<std::string> words(const std::string& s) {
  std::set<std::string> out;
  std::string w;
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c)) {
      w.push_back(static_cast<char>(std::tolower(c)));
    } else if (!w.empty()) {
      out.insert(w);
      w.clear();
    }
  }
  if (!w.empty()) out.insert(w);
  return out;
}

}  // namespace

double relation_similarity(const std::string& a, const std::string& b) {
  const auto wa = words(a), wb = words(b);
  if (wa.empty() && wb.empty()) return 1.0;
  std::size_t common = 0;
  for (const auto& w : wa) common += wb.count(w);
  return 2.0 * static_cast<double>(common) / static_cast<double>(wa.size() + wb.size());
}

bool relation_hit(const std::string& text, const std::string& target, const std::vector<std::string>& vocabulary,
                  std::size_t k, double threshold) {
  const double own = relation_similarity(text, target);
  if (own > threshold) return true;
  bool in_vocabulary = false;
  std::size_t better = 0;
  for (const auto& v : vocabulary) {
    if (v == target) {
      in_vocabulary = true;
      continue;
    }
    better += relation_similarity(text, v) > own;
  }
  return in_vocabulary && better < k;
}

}  // namespace fsg::eval
