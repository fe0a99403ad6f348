#include "query/label_matcher.h"

#include <cctype>
#include <string>
#include <vector>

namespace fsg::ql {
namespace {

std::string normalise(std::string_view s) {
  std::string out;
  bool space = false;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ', space = false;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

std::vector<std::string> alternatives(std::string_view label) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = label.find('/', start);
    const std::string alt = normalise(label.substr(start, slash == std::string_view::npos ? slash : slash - start));
    if (!alt.empty()) out.push_back(alt);
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  return out;
}

std::string head_noun(const std::string& phrase) {
  // "chest of drawers" -> "chest": the head precedes "of"; otherwise the last word.
  const std::size_t of = phrase.find(" of ");
  const std::string core = of == std::string::npos ? phrase : phrase.substr(0, of);
  const std::size_t sp = core.rfind(' ');
  std::string h = sp == std::string::npos ? core : core.substr(sp + 1);
  if (h.size() > 3 && h.back() == 's' && h[h.size() - 2] != 's') h.pop_back();
  return h;
}

// Head-noun matcher: `handle` matches "drawer handle", not "handle bar".
// The open-vocabulary synonyms come from fsg::LabelSimilarity once linked.
class HeadNounMatcher final : public LabelMatcher {
 public:
  double match(std::string_view term, std::string_view label) const override {
    const std::string t = normalise(term);
    double best = 0.0;
    for (const std::string& alt : alternatives(label)) {
      if (alt == t) return 1.0;
      if (head_noun(alt) == head_noun(t) && (t.find(' ') == std::string::npos || alt.find(t) != std::string::npos))
        best = std::max(best, 0.9);
    }
    return best;
  }
  std::string name() const override { return "head-noun"; }
};

}  // namespace

bool exact_label_match(std::string_view term, std::string_view label) {
  const std::string t = normalise(term);
  if (normalise(label) == t) return true;
  for (const std::string& alt : alternatives(label))
    if (alt == t) return true;
  return false;
}

const LabelMatcher& default_label_matcher() {
  static const HeadNounMatcher m;
  return m;
}

}  // namespace fsg::ql
