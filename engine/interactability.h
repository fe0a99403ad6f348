// The interactability map M: which carriers and units each object type has,
// which role a label may take, the relation phrase of each part, and which
// units operate which objects from afar (remote edges: switch -> light). A default
// map for common indoor categories ships as data/interactability.json (built
// into the library); a sequence's own map replaces or extends it.
#pragma once

#include "engine/graph.h"

#include <map>
#include <optional>
#include <set>
#include <string>

namespace fsg {

class InteractabilityMap {
 public:
  // The built-in default map.
  static const InteractabilityMap& default_map();
  // Parses a map (format "fsg-interactability"); throws std::invalid_argument
  // naming `source` and the offending key.
  static InteractabilityMap from_json(const std::string& text, const std::string& source);
  // Adds (and where a key exists, replaces) the entries of `other`.
  void extend(const InteractabilityMap& other);

  // Role a label takes when the front end gives none (ref: a label that may be
  // a unit or a carrier is a unit first, then a carrier; anything else is an object).
  Role role_of(const std::string& label) const;
  // May a detection labelled so have this role? True for labels the map does
  // not describe. The engine overrides a front-end role the map rules out
  // ("drawer" as an object) with role_of: the map says which roles a label may take.
  bool may_take(const std::string& label, Role role) const;
  bool knows_object(const std::string& object_label) const;
  // Semantic constraint of candidate 2D edges: may `fine_label` (role `fine_role`) be a part of `object_label`?
  bool allows(const std::string& object_label, const std::string& fine_label, Role fine_role) const;
  // Role feasibility r_f^C(o): the map lists `fine_label` as a carrier of
  // `object_label`; a unit is feasible when listed for the object or for one of its carriers.
  bool carrier_feasible(const std::string& object_label, const std::string& fine_label) const;
  bool unit_feasible(const std::string& object_label, const std::string& fine_label) const;
  // C_prior(c, u): 1 when the carrier type lists the unit type, 0 when the map
  // describes the carrier type without it, 0.5 when the map does not describe the carrier type.
  // A part word counts as the described carrier types it names (1 when one lists the unit).
  double carrier_unit_prior(const std::string& carrier_label, const std::string& unit_label) const;
  // Relation phrase for the edge parent <- child ("" when the map has none).
  std::string relation(const std::string& child_label, Role parent_role) const;
  // Remote edges: may the unit `unit_label` operate `object_label` from afar
  // ("light switch" -> "ceiling light", "tv remote" -> "television")?
  bool remote_allows(const std::string& object_label, const std::string& unit_label) const;
  std::string remote_relation(const std::string& unit_label) const;
  // Part words (section `part_words`): a generic word a front end uses for a
  // part without naming its type ("panel" for a door or a control panel,
  // "hardware" for a handle or a knob). The part types it may name; empty
  // for other labels. Feasibility (carrier_feasible, unit_feasible) counts a
  // part word as each type it names.
  std::set<std::string> parts_named(const std::string& label) const;

  // Canonical key of a label in this map: lower case, single spaces, tried as
  // is, without a plural "s", then by ever shorter word suffixes
  // ("oven control panel" -> "control panel", "drawer handle" -> "handle").
  // Empty when nothing matches.
  std::string lookup(const std::string& label, const std::set<std::string>& keys) const;
  // The key describing `label` in the role's section (objects, carriers or
  // units; "" when the map does not describe it in that role).
  std::string key_of(const std::string& label, Role role) const;

  std::string to_json() const;

 private:
  struct ObjectEntry {
    std::set<std::string> carriers, units;
  };
  struct CarrierEntry {
    std::set<std::string> units;
    std::string relation;
  };
  std::map<std::string, ObjectEntry> objects_;
  std::map<std::string, CarrierEntry> carriers_;
  std::map<std::string, std::string> units_;  // unit -> relation
  struct RemoteEntry {
    std::set<std::string> targets;  // object types it operates
    std::string relation;
  };
  std::map<std::string, RemoteEntry> remotes_;  // remote unit -> targets
  std::map<std::string, std::set<std::string>> part_words_;  // generic word -> part types it may name
  std::set<std::string> object_keys_, carrier_keys_, unit_keys_, remote_keys_, part_word_keys_;
  // `fine_label`, or a part type it names, is in `listed`.
  bool listed_part(const std::string& fine_label, const std::set<std::string>& listed) const;
  void rebuild_keys();
};

// Lower case, trimmed, runs of white space as one space.
std::string normalise_label(const std::string& label);

}  // namespace fsg
