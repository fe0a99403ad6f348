#include "engine/labels/label_embeddings.h"

#include "engine/labels/label_text.h"

#include "io/json_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fsg {

void LabelEmbeddings::add(std::string label, std::vector<float> v, const std::string& where) {
  const std::string key = normalize_label(label);
  if (key.empty()) throw std::runtime_error(where + ": empty label");
  if (v.empty()) throw std::runtime_error(where + ": label '" + label + "' has no vector components");
  if (dim_ == 0) dim_ = v.size();
  if (v.size() != dim_)
    throw std::runtime_error(where + ": label '" + label + "' has " + std::to_string(v.size()) +
                             " components, expected " + std::to_string(dim_));
  double norm = 0.0;
  for (const float x : v) {
    if (!std::isfinite(x)) throw std::runtime_error(where + ": label '" + label + "' has a non-finite component");
    norm += static_cast<double>(x) * x;
  }
  if (norm <= 0.0) throw std::runtime_error(where + ": label '" + label + "' has an all-zero vector");
  const double inv = 1.0 / std::sqrt(norm);
  for (float& x : v) x = static_cast<float>(x * inv);
  vectors_[key] = std::move(v);  // a repeated label: the last one wins, as in a JSON object
}

LabelEmbeddings LabelEmbeddings::parse(std::istream& in, const std::string& source) {
  LabelEmbeddings e;
  e.source_ = source;
  std::stringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw std::runtime_error(source + ": no embeddings");
  if (text[first] == '{') {
    try {
      const io::Document doc = io::Document::parse(text, source);
      doc.root().for_each_member([&](const std::string& label, const io::Value& list) {
        if (!list.is_array()) list.fail("expected an array of numbers");
        std::vector<float> v;
        for (std::size_t k = 0; k < list.size(); ++k) {
          const double x = list[k].number();
          // A float holds it (converting a larger double is undefined behaviour).
          if (std::abs(x) > std::numeric_limits<float>::max()) list[k].fail("is beyond the float range");
          v.push_back(static_cast<float>(x));
        }
        e.add(label, std::move(v), source);
      });
    } catch (const io::InputError& ex) {
      throw std::runtime_error(ex.what());
    }
  } else {
    std::istringstream lines(text);
    std::string line;
    for (int n = 1; std::getline(lines, line); ++n) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
      const std::string where = source + " line " + std::to_string(n);
      const std::size_t tab = line.find('\t');
      if (tab == std::string::npos) throw std::runtime_error(where + ": expected 'label<TAB>numbers'");
      std::istringstream nums(line.substr(tab + 1));
      std::vector<float> v;
      std::string tok;
      while (nums >> tok) {
        try {
          std::size_t used = 0;
          v.push_back(std::stof(tok, &used));
          if (used != tok.size()) throw std::invalid_argument(tok);
        } catch (const std::exception&) {
          throw std::runtime_error(where + ": '" + tok + "' is not a number");
        }
      }
      e.add(line.substr(0, tab), std::move(v), where);
    }
  }
  if (e.vectors_.empty()) throw std::runtime_error(source + ": no embeddings");
  return e;
}

LabelEmbeddings LabelEmbeddings::from_pairs(const std::vector<std::pair<std::string, std::vector<float>>>& pairs,
                                            const std::string& source) {
  LabelEmbeddings e;
  e.source_ = source;
  for (const auto& [label, v] : pairs) e.add(label, v, source);
  if (e.vectors_.empty()) throw std::runtime_error(source + ": no embeddings");
  return e;
}

const std::vector<float>* LabelEmbeddings::find(std::string_view label) const {
  const auto it = vectors_.find(normalize_label(label));
  return it == vectors_.end() ? nullptr : &it->second;
}

std::optional<double> LabelEmbeddings::cosine(std::string_view a, std::string_view b) const {
  const auto* va = find(a);
  const auto* vb = find(b);
  if (!va || !vb) return std::nullopt;
  double dot = 0.0;
  for (std::size_t i = 0; i < dim_; ++i) dot += static_cast<double>((*va)[i]) * (*vb)[i];
  return std::clamp(dot, 0.0, 1.0);
}

}  // namespace fsg
