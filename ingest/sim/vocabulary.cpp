#include "ingest/sim/vocabulary.h"

#include <map>
#include <mutex>

namespace fsg::sim {
namespace {

const std::vector<LabelInfo>& table() {
  static const std::vector<LabelInfo> t = {
      {"cabinet", {"cabinet", "cupboard", "kitchen cabinet", "base cabinet"}, {"dresser", "drawer"}},
      {"drawer", {"drawer", "kitchen drawer", "cabinet drawer"}, {"door", "cabinet"}},
      {"door", {"door", "cabinet door", "cupboard door"}, {"drawer", "panel"}},
      {"handle", {"handle", "drawer handle", "bar handle", "door handle"}, {"knob"}},
      {"knob", {"knob", "round knob", "drawer knob"}, {"handle", "button"}},
      {"oven", {"oven", "stove", "cooker"}, {"cabinet", "dishwasher"}},
      {"control panel", {"control panel", "oven control panel", "panel"}, {"drawer"}},
      {"fridge", {"fridge", "refrigerator"}, {"cabinet", "wardrobe"}},
      {"sink", {"sink", "kitchen sink"}, {"counter"}},
      {"faucet", {"faucet", "tap", "kitchen faucet"}, {"handle"}},
      {"kettle", {"kettle", "electric kettle", "tea kettle"}, {"pot", "jar"}},
      {"lid", {"lid", "cover"}, {"cap"}},
      {"bottle", {"bottle", "glass bottle", "water bottle"}, {"jar", "cup"}},
      {"cap", {"cap", "bottle cap", "screw cap"}, {"lid", "knob"}},
      {"pot", {"pot", "cooking pot", "saucepan"}, {"kettle", "bowl"}},
      {"jar", {"jar", "glass jar", "storage jar"}, {"bottle", "cup"}},
      {"cup", {"cup", "mug"}, {"jar", "bowl"}},
      {"table", {"table", "dining table", "desk"}, {"counter"}},
      {"dresser", {"dresser", "chest of drawers", "drawer chest"}, {"cabinet", "nightstand"}},
      {"nightstand", {"nightstand", "bedside table", "night table"}, {"dresser", "cabinet"}},
      {"wardrobe", {"wardrobe", "closet", "armoire"}, {"cabinet", "fridge"}},
      {"light switch", {"light switch", "switch", "wall switch"}, {"outlet", "button"}},
      {"ceiling light", {"ceiling light", "ceiling lamp", "light"}, {"lamp"}},
      {"remote control", {"remote control", "remote", "tv remote"}, {"phone"}},
      {"television", {"television", "tv", "monitor"}, {"picture"}},
      {"bed", {"bed", "double bed"}, {"sofa"}},
  };
  return t;
}

}  // namespace

const LabelInfo& label_info(const std::string& canonical) {
  static const std::map<std::string, const LabelInfo*> index = [] {
    std::map<std::string, const LabelInfo*> m;
    for (const LabelInfo& l : table()) m[l.canonical] = &l;
    return m;
  }();
  static std::map<std::string, LabelInfo> unknown;  // map nodes are stable: references stay valid
  static std::mutex mutex;
  const auto it = index.find(canonical);
  if (it != index.end()) return *it->second;
  std::lock_guard<std::mutex> lock(mutex);
  auto [u, inserted] = unknown.try_emplace(canonical, LabelInfo{canonical, {canonical}, {}});
  return u->second;
}

std::string ground_truth_label(const std::string& canonical) {
  const LabelInfo& l = label_info(canonical);
  return l.synonyms.size() > 1 && l.synonyms[1].find(canonical) == std::string::npos
             ? canonical + " / " + l.synonyms[1]
             : canonical;
}

const std::string& hypernym_of(const std::string& canonical) {
  // WordNet's direct or near hypernyms of the scene's labels, the words a
  // detector prompted with a broad vocabulary returns for them.
  static const std::map<std::string, std::string> h = {
      {"cabinet", "furniture"},   {"dresser", "furniture"},  {"nightstand", "furniture"}, {"wardrobe", "furniture"},
      {"table", "furniture"},     {"bed", "furniture"},      {"oven", "appliance"},       {"fridge", "appliance"},
      {"kettle", "container"},    {"pot", "container"},      {"cup", "container"},        {"bottle", "container"},
      {"jar", "container"},       {"sink", "basin"},         {"faucet", "fixture"},       {"ceiling light", "fixture"},
      {"television", "device"},   {"remote control", "device"}, {"light switch", "device"}, {"drawer", "compartment"},
      {"door", "panel"},          {"handle", "hardware"},    {"knob", "hardware"},        {"lid", "cover"},
      {"cap", "cover"}};
  static const std::string none;
  const auto it = h.find(canonical);
  return it == h.end() ? none : it->second;
}

const std::vector<std::string>& known_labels() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v;
    for (const LabelInfo& l : table()) v.push_back(l.canonical);
    return v;
  }();
  return all;
}

}  // namespace fsg::sim
