#include "engine/interactability.h"

#include "io/json_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

namespace fsg {

// Generated at build time from data/interactability.json (engine/CMakeLists.txt).
extern const char* const kDefaultInteractabilityJson;

std::string normalise_label(const std::string& label) {
  std::string out;
  bool space = false;
  for (char ch : label) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isspace(c) || ch == '_') {
      space = !out.empty();
      continue;
    }
    if (space) out.push_back(' ');
    space = false;
    out.push_back(static_cast<char>(std::tolower(c)));
  }
  return out;
}

namespace {

using nlohmann::json;

std::set<std::string> read_names(const io::Value& j) {
  std::set<std::string> out;
  if (!j.is_array()) j.fail("must be an array of labels");
  for (std::size_t i = 0; i < j.size(); ++i) out.insert(normalise_label(j[i].text()));
  return out;
}

std::string relation_of(const io::Value& entry) {
  auto r = entry.get("relation");
  return r ? r->text() : std::string();
}

// An entry may hold only the keys its section defines.
void known_keys(const io::Value& entry, std::initializer_list<const char*> keys) {
  entry.for_each_member([&](const std::string& k, const io::Value& v) {
    for (const char* known : keys)
      if (k == known) return;
    v.fail("unknown key");
  });
}

std::string singular(const std::string& s) {
  if (s.size() > 3 && s.compare(s.size() - 3, 3, "ies") == 0) return s.substr(0, s.size() - 3) + "y";
  if (s.size() > 2 && s.back() == 's' && s[s.size() - 2] != 's') return s.substr(0, s.size() - 1);
  return s;
}

}  // namespace

std::string InteractabilityMap::lookup(const std::string& label, const std::set<std::string>& keys) const {
  const std::string n = normalise_label(label);
  if (n.empty()) return "";
  // The whole label, then ever shorter word suffixes: "oven control panel"
  // -> "control panel" -> "panel".
  for (std::size_t start = 0; start != std::string::npos;) {
    const std::string tail = n.substr(start);
    if (keys.count(tail)) return tail;
    if (keys.count(singular(tail))) return singular(tail);
    const auto sp = n.find(' ', start);
    start = sp == std::string::npos ? sp : sp + 1;
  }
  return "";
}

std::string InteractabilityMap::key_of(const std::string& label, Role role) const {
  return lookup(label, role == Role::Object ? object_keys_ : role == Role::Carrier ? carrier_keys_ : unit_keys_);
}

void InteractabilityMap::rebuild_keys() {
  object_keys_.clear();
  carrier_keys_.clear();
  unit_keys_.clear();
  for (const auto& [k, v] : objects_) object_keys_.insert(k);
  for (const auto& [k, v] : carriers_) carrier_keys_.insert(k);
  for (const auto& [k, v] : units_) unit_keys_.insert(k);
  // Parts named only inside an object entry still have their role.
  for (const auto& [k, v] : objects_) {
    carrier_keys_.insert(v.carriers.begin(), v.carriers.end());
    unit_keys_.insert(v.units.begin(), v.units.end());
  }
  for (const auto& [k, v] : carriers_) unit_keys_.insert(v.units.begin(), v.units.end());
  // A remote is a unit; what it operates is an object.
  part_word_keys_.clear();
  for (const auto& [k, v] : part_words_) part_word_keys_.insert(k);
  remote_keys_.clear();
  for (const auto& [k, v] : remotes_) {
    remote_keys_.insert(k);
    unit_keys_.insert(k);
    object_keys_.insert(v.targets.begin(), v.targets.end());
  }
}

InteractabilityMap InteractabilityMap::from_json(const std::string& text, const std::string& source) {
  try {
    const io::Document doc = io::Document::parse(text, source);
    const io::Value root = doc.root();
    if (!root.is_object()) root.fail("expected a JSON object");
    if (auto f = root.get("format"); f && (!f->is_string() || f->text() != "fsg-interactability"))
      f->fail("must be \"fsg-interactability\"");
    InteractabilityMap m;
    root.for_each_member([&](const std::string& key, const io::Value& section) {
      if (key == "format" || key == "version") return;
      if (key != "objects" && key != "carriers" && key != "units" && key != "remotes" && key != "part_words")
        section.fail("unknown section (expected objects, carriers, units, remotes or part_words)");
      if (!section.is_object()) section.fail("must be an object");
      section.for_each_member([&](const std::string& label, const io::Value& e) {
        const std::string name = normalise_label(label);
        if (name.empty() || !e.is_object()) e.fail("must be an object with a label");
        if (label.find('\0') != std::string::npos) e.fail("label contains a NUL character");
        if (key == "objects") {
          known_keys(e, {"carriers", "units"});
          ObjectEntry o;
          if (auto v = e.get("carriers")) o.carriers = read_names(*v);
          if (auto v = e.get("units")) o.units = read_names(*v);
          m.objects_[name] = o;
        } else if (key == "carriers") {
          known_keys(e, {"units", "relation"});
          CarrierEntry c;
          if (auto v = e.get("units")) c.units = read_names(*v);
          c.relation = relation_of(e);
          m.carriers_[name] = c;
        } else if (key == "part_words") {
          known_keys(e, {"names"});
          const io::Value names = e.at("names");
          std::set<std::string> parts = read_names(names);
          if (parts.empty()) names.fail("must name at least one part type");
          m.part_words_[name] = std::move(parts);
        } else if (key == "remotes") {
          known_keys(e, {"targets", "relation"});
          RemoteEntry r;
          const io::Value targets = e.at("targets");
          r.targets = read_names(targets);
          if (r.targets.empty()) targets.fail("must name at least one target");
          r.relation = relation_of(e);
          m.remotes_[name] = r;
        } else {
          known_keys(e, {"relation"});
          m.units_[name] = relation_of(e);
        }
      });
    });
    m.rebuild_keys();
    return m;
  } catch (const io::InputError& e) {
    throw std::invalid_argument(e.what());
  }
}

const InteractabilityMap& InteractabilityMap::default_map() {
  static const InteractabilityMap m = from_json(kDefaultInteractabilityJson, "data/interactability.json");
  return m;
}

void InteractabilityMap::extend(const InteractabilityMap& other) {
  for (const auto& [k, v] : other.objects_) objects_[k] = v;
  for (const auto& [k, v] : other.carriers_) carriers_[k] = v;
  for (const auto& [k, v] : other.units_) units_[k] = v;
  for (const auto& [k, v] : other.remotes_) remotes_[k] = v;
  for (const auto& [k, v] : other.part_words_) part_words_[k] = v;
  rebuild_keys();
}

Role InteractabilityMap::role_of(const std::string& label) const {
  // An exact (or plural) object name wins over a part read from the last word:
  // "kitchen cabinet" is an object even though "cabinet" is too, "door handle" is a unit.
  const std::string n = normalise_label(label);
  if (object_keys_.count(n) || object_keys_.count(singular(n))) {
    if (!unit_keys_.count(n) && !carrier_keys_.count(n)) return Role::Object;
  }
  if (!lookup(label, unit_keys_).empty()) return Role::Unit;
  if (!lookup(label, carrier_keys_).empty()) return Role::Carrier;
  return Role::Object;
}

bool InteractabilityMap::may_take(const std::string& label, Role role) const {
  const bool object = !lookup(label, object_keys_).empty();
  const bool carrier = !lookup(label, carrier_keys_).empty();
  const bool unit = !lookup(label, unit_keys_).empty();
  if (!object && !carrier && !unit) return true;  // a label the map does not describe
  return role == Role::Object ? object : role == Role::Carrier ? carrier : unit;
}

bool InteractabilityMap::knows_object(const std::string& object_label) const {
  return !lookup(object_label, object_keys_).empty();
}

std::set<std::string> InteractabilityMap::parts_named(const std::string& label) const {
  // Only a label the map does not describe otherwise: "control panel" is a
  // carrier of its own, not the part word "panel".
  if (!lookup(label, object_keys_).empty() || !lookup(label, carrier_keys_).empty() ||
      !lookup(label, unit_keys_).empty())
    return {};
  const std::string n = normalise_label(label);
  const std::string w = part_word_keys_.count(n) ? n : part_word_keys_.count(singular(n)) ? singular(n) : "";
  return w.empty() ? std::set<std::string>{} : part_words_.at(w);
}

bool InteractabilityMap::listed_part(const std::string& fine_label, const std::set<std::string>& listed) const {
  if (!lookup(fine_label, listed).empty()) return true;
  for (const std::string& t : parts_named(fine_label))
    if (!lookup(t, listed).empty()) return true;
  return false;
}

bool InteractabilityMap::carrier_feasible(const std::string& object_label, const std::string& fine_label) const {
  const std::string o = lookup(object_label, object_keys_);
  const auto it = objects_.find(o);  // remote targets are objects without an entry
  return it != objects_.end() && listed_part(fine_label, it->second.carriers);
}

bool InteractabilityMap::unit_feasible(const std::string& object_label, const std::string& fine_label) const {
  const std::string o = lookup(object_label, object_keys_);
  const auto it = objects_.find(o);
  if (it == objects_.end()) return false;
  if (listed_part(fine_label, it->second.units)) return true;
  // A unit of one of the object's carriers is a unit of the object too (a
  // kettle's lid has a knob: kettle <- knob is a candidate, stage 4 moves it).
  for (const std::string& c : it->second.carriers) {
    const auto ct = carriers_.find(c);
    if (ct != carriers_.end() && listed_part(fine_label, ct->second.units)) return true;
  }
  return false;
}

bool InteractabilityMap::allows(const std::string& object_label, const std::string& fine_label, Role fine_role) const {
  if (fine_role == Role::Carrier) return carrier_feasible(object_label, fine_label);
  if (fine_role == Role::Unit) return unit_feasible(object_label, fine_label);
  return false;
}

double InteractabilityMap::carrier_unit_prior(const std::string& carrier_label, const std::string& unit_label) const {
  std::set<std::string> described;
  for (const auto& [k, v] : carriers_) described.insert(k);
  const std::string c = lookup(carrier_label, described);
  if (!c.empty()) return lookup(unit_label, carriers_.at(c).units).empty() ? 0.0 : 1.0;
  // A part word ("cover" for a lid) is each described carrier type it names,
  // as feasibility counts it: 1 when one of them lists the unit.
  bool named = false;
  for (const std::string& t : parts_named(carrier_label)) {
    if (!carriers_.count(t)) continue;
    named = true;
    if (!lookup(unit_label, carriers_.at(t).units).empty()) return 1.0;
  }
  return named ? 0.0 : 0.5;  // 0.5: a carrier type the map does not describe
}

std::string InteractabilityMap::relation(const std::string& child_label, Role parent_role) const {
  (void)parent_role;
  const std::string u = lookup(child_label, unit_keys_);
  if (!u.empty()) {
    const auto it = units_.find(u);
    if (it != units_.end()) return it->second;
  }
  const std::string c = lookup(child_label, carrier_keys_);
  if (!c.empty()) {
    const auto it = carriers_.find(c);
    if (it != carriers_.end()) return it->second.relation;
  }
  return "";
}

bool InteractabilityMap::remote_allows(const std::string& object_label, const std::string& unit_label) const {
  const std::string u = lookup(unit_label, remote_keys_);
  return !u.empty() && !lookup(object_label, remotes_.at(u).targets).empty();
}

std::string InteractabilityMap::remote_relation(const std::string& unit_label) const {
  const std::string u = lookup(unit_label, remote_keys_);
  return u.empty() ? "" : remotes_.at(u).relation;
}

std::string InteractabilityMap::to_json() const {
  json j;
  j["format"] = "fsg-interactability";
  j["version"] = 1;
  j["objects"] = json::object();
  j["carriers"] = json::object();
  j["units"] = json::object();
  for (const auto& [k, v] : objects_) j["objects"][k] = {{"carriers", v.carriers}, {"units", v.units}};
  for (const auto& [k, v] : carriers_) j["carriers"][k] = {{"units", v.units}, {"relation", v.relation}};
  for (const auto& [k, v] : units_) j["units"][k] = {{"relation", v}};
  j["remotes"] = json::object();
  for (const auto& [k, v] : remotes_) j["remotes"][k] = {{"targets", v.targets}, {"relation", v.relation}};
  if (!part_words_.empty()) {
    j["part_words"] = json::object();
    for (const auto& [k, v] : part_words_) j["part_words"][k] = {{"names", v}};
  }
  return j.dump(2);
}

}  // namespace fsg
