// Maximum-weight one-to-one assignment (Hungarian / Kuhn-Munkres, O(n^2 m)).
#pragma once

#include <vector>

namespace fsg::eval {

// weight[r][c] >= 0; rows and columns may differ in number. Returns, per row,
// the assigned column or -1. Pairs of weight 0 are reported as unassigned.
std::vector<int> max_weight_assignment(const std::vector<std::vector<double>>& weight);

}  // namespace fsg::eval
