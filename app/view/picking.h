#pragma once
// Which player a click means, and which player is nearest the ball.
#include <optional>

#include "app/view/field_transform.h"
#include "model/world_state.h"

namespace fieldlens::view {

// The on-pitch player nearest `screen_point` within `max_pixels` of its centre.
std::optional<model::PlayerRef> pick_player(const model::WorldState& world,
                                            const FieldTransform& transform,
                                            const model::Vec2& screen_point, double max_pixels);
// The on-pitch player nearest the ball (of `side` only, when given).
std::optional<model::PlayerRef> nearest_to_ball(const model::WorldState& world,
                                                std::optional<model::Side> side = std::nullopt);

}  // namespace fieldlens::view
