#include "episode/collision_anatomy.hpp"

namespace ecosim {

std::string_view collision_mover_name(CollisionMover m) {
  switch (m) {
    case CollisionMover::Ego:
      return "ego";
    case CollisionMover::Other:
      return "other";
    case CollisionMover::Both:
      return "both";
    case CollisionMover::Neither:
      return "neither";
  }
  return "unknown";
}

}  // namespace ecosim
