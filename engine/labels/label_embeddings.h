// Label embeddings supplied by a front end (for example CLIP text features):
// a map from label text to a vector. Parsed from a stream (docs/labels.md,
// "Embeddings"); loading the file is wordnet_loader.h's job.
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fsg {

class LabelEmbeddings {
 public:
  // Two formats, told apart by the first non-blank character:
  //  - '{': a JSON object {"label": [x, y, ...], ...};
  //  - otherwise text lines "label<TAB>x y z ...", '#' lines and blank lines ignored.
  // Keys are stored normalised (normalize_label). All vectors must have the same
  // non-zero dimension and finite, not all-zero components. Throws
  // std::runtime_error("<source> line N: ...") (or "<source>: ..." for JSON).
  static LabelEmbeddings parse(std::istream& in, const std::string& source);
  // The same rules for vectors a front end has in memory (for example read
  // from its detection files); errors read "<source>: label 'x' ...".
  static LabelEmbeddings from_pairs(const std::vector<std::pair<std::string, std::vector<float>>>& pairs,
                                    const std::string& source);

  const std::string& source() const { return source_; }
  std::size_t dimension() const { return dim_; }
  std::size_t size() const { return vectors_.size(); }

  // The unit vector for a label (looked up by its normalised text), if any.
  const std::vector<float>* find(std::string_view label) const;

  // Cosine of the two stored vectors, clamped to [0, 1] (negative cosines mean
  // "unrelated" for a similarity in [0, 1]); nullopt when either is missing.
  std::optional<double> cosine(std::string_view a, std::string_view b) const;

 private:
  void add(std::string label, std::vector<float> v, const std::string& where);

  std::string source_;
  std::size_t dim_{0};
  std::unordered_map<std::string, std::vector<float>> vectors_;
};

}  // namespace fsg
