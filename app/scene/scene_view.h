#pragma once
// A scene into the view and back, the one way `render --scene`, File > Open scene / New
// sandbox and File > Save scene all use: the scene's base world is the whole timeline (one
// show), its edits the view's what-if layer, plus d_unit, formations and the selection.
#include "app/scene/scene_file.h"
#include "app/view/view_state.h"

namespace fieldlens::scene {

// Sets the view's what-if layer (history starts afresh), d_unit, formations, selection
// (a player; the ball selects nobody) and show 0.
void show_scene(const Scene& scene, view::ViewState& view);

// What the view shows over `base` (the recorded show at view.current) as a scene. Params
// other than d_unit keep their defaults; formations default to 4-4-2 when the view has none.
Scene scene_of_view(const view::ViewState& view, const model::WorldState& base, const model::FieldGeometry& field,
                    const model::PlayerTypes& types, SceneSource source);

}  // namespace fieldlens::scene
