// The simulator's open vocabulary: for each canonical label, the alternatives
// written into ground truth ("cabinet / cupboard"), the synonyms a detector
// may say instead, and labels it can be confused with.
#pragma once

#include <string>
#include <vector>

namespace fsg::sim {

struct LabelInfo {
  std::string canonical;
  std::vector<std::string> synonyms;    // what a detector says; the first is the canonical label
  std::vector<std::string> confusions;  // plausible wrong labels
};

// Known labels; an unknown label gets {label, {label}, {}}.
const LabelInfo& label_info(const std::string& canonical);
// The ground-truth label: the canonical label, plus " / alternative" when the
// label has a common synonym (as SceneFun3D writes "chest of drawers / dresser").
std::string ground_truth_label(const std::string& canonical);
// The broader term an open-vocabulary detector falls back to ("furniture" for
// a cabinet, "container" for a cup); empty when the label has none.
const std::string& hypernym_of(const std::string& canonical);
// Every canonical label (for false positives).
const std::vector<std::string>& known_labels();

// Relation texts (SceneFun3D / OpenFunGraph vocabulary where it has one).
namespace relation {
inline const char* const kDrawer = "pull to open or close a drawer";
inline const char* const kDoor = "pull to open or close";
inline const char* const kRotateOpen = "rotate to open or close";
inline const char* const kSetting = "rotate to adjust the setting";
inline const char* const kControl = "control";
inline const char* const kSwitch = "control, turn on or turn off";
inline const char* const kWater = "control the water flow";
inline const char* const kLift = "hold to lift or pour";
}  // namespace relation

}  // namespace fsg::sim
