#pragma once
#include "model/vec2.h"

namespace model {

struct Ball {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();

  bool operator==(const Ball&) const = default;
};

}  // namespace model
