// What happens in a run, as typed values: the bodies of the scene and their pairs, and the
// events that end a phase or mark a gait's lift and landing. They are written as text only
// at the edges (summary.json, the CLI, messages) by to_string, in the forms
//   "finger 2 link 3", "finger 1 tip", "object"; "finger 1 link 3 / object";
//   "end", "fc_lost", "clearance: finger 1 link 3 / object", "joint_limit: finger 1 joint 2",
//   "holding_force", "load_limit: finger 2 normal force", "lift finger 3", "move finger 3", "place
//   finger 3", "park finger 3", "failure: CAUSE".
#pragma once

#include <optional>
#include <string>

namespace fingergait::sim {

// A body that the interference check measures: the object, or a finger's link or tip.
struct BodyId {
  enum class Kind { object, link, tip };
  Kind kind = Kind::object;
  int finger = -1;  // 0-based; −1 for the object
  int link = -1;    // 0-based link (0, 1, 2) of Kind::link; −1 otherwise

  static BodyId object() { return {}; }
  static BodyId link_of(int finger, int link) { return {Kind::link, finger, link}; }
  static BodyId tip_of(int finger) { return {Kind::tip, finger, -1}; }
  bool operator==(const BodyId&) const = default;
};

// Two bodies, as the interference check reports its closest pair: a finger's body first, the
// object second; of a finger's own two bodies, the tip first.
struct BodyPair {
  BodyId a, b;
  bool operator==(const BodyPair&) const = default;
};

std::string to_string(const BodyId& body);
std::string to_string(const BodyPair& pair);
// The pair's text, "" for none.
std::string to_string(const std::optional<BodyPair>& pair);

enum class EventKind {
  end,            // the phase's commanded motion completed
  fc_lost,        // the contacts in touch (a slide's holders) are no longer force-closure
  clearance,      // the clearance of `pair` reached clearance_threshold
  joint_limit,    // joint `joint` of finger `finger` reached its limit
  holding_force,  // a slide's holders would need more than max_holding_force
  load_limit,     // the touching fingers cannot carry a load within the hand's limits
  lift,           // a gait lifts finger `finger` from the object
  move,           // a gait moves finger `finger`, which was not in contact
  place,          // a gait puts finger `finger` down on the object
  park,           // a gait parks finger `finger` in the air
  failure,        // the run failed here; `cause` says why
};

struct Event {
  double t = 0.0;
  int phase = 0;
  EventKind kind = EventKind::end;
  int finger = -1;               // lift, move, place, park, joint_limit: 0-based
  int joint = -1;                // joint_limit: 0-based
  std::optional<BodyPair> pair;  // clearance
  std::string cause;             // failure: the failure's cause; load_limit: which limit
};

// The event's text (summary.json's events[].cause and phases[].stopped_by).
std::string to_string(const Event& event);

}  // namespace fingergait::sim
