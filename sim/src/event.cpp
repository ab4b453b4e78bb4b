// The texts of bodies, pairs and events (event.h).
#include "fingergait/sim/event.h"

namespace fingergait::sim {

std::string to_string(const BodyId& body) {
  switch (body.kind) {
    case BodyId::Kind::object:
      return "object";
    case BodyId::Kind::link:
      return "finger " + std::to_string(body.finger + 1) + " link " + std::to_string(body.link + 1);
    case BodyId::Kind::tip:
      return "finger " + std::to_string(body.finger + 1) + " tip";
  }
  return "?";
}

std::string to_string(const BodyPair& pair) {
  return to_string(pair.a) + " / " + to_string(pair.b);
}

std::string to_string(const std::optional<BodyPair>& pair) {
  return pair ? to_string(*pair) : std::string();
}

std::string to_string(const Event& e) {
  const std::string finger = "finger " + std::to_string(e.finger + 1);
  switch (e.kind) {
    case EventKind::end:
      return "end";
    case EventKind::fc_lost:
      return "fc_lost";
    case EventKind::clearance:
      return "clearance: " + to_string(e.pair);
    case EventKind::joint_limit:
      return "joint_limit: " + finger + " joint " + std::to_string(e.joint + 1);
    case EventKind::holding_force:
      return "holding_force";
    case EventKind::load_limit:
      return "load_limit: " + e.cause;
    case EventKind::lift:
      return "lift " + finger;
    case EventKind::move:
      return "move " + finger;
    case EventKind::place:
      return "place " + finger;
    case EventKind::park:
      return "park " + finger;
    case EventKind::failure:
      return "failure: " + e.cause;
  }
  return "?";
}

}  // namespace fingergait::sim
