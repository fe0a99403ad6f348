#include "query/label_matcher.h"

#include <algorithm>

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

}  // namespace

bool exact_label_match(std::string_view term, std::string_view label) {
  const std::string t = normalise(term);
  if (normalise(label) == t) return true;
  for (const std::string& alt : alternatives(label))
    if (alt == t) return true;
  return false;
}


}  // namespace fsg::ql
