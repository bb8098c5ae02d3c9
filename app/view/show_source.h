#pragma once
// What the views read: a sequence of shows and the game's parameters. The views never own
// game state; a log, a live connection or a test's hand-built worlds implement this.
#include <cstddef>
#include <string>
#include <vector>

#include "model/field_geometry.h"
#include "model/measure.h"
#include "model/player_type.h"
#include "model/world_state.h"

namespace fieldlens::view {

struct TimelineMark {
  enum class Kind { Goal, PlayMode } kind = Kind::PlayMode;
  std::size_t show_index = 0;
  int cycle = 0;
  std::string label;  // "goal_r 0-1", "corner_kick_l"
};

class ShowSource {
 public:
  virtual ~ShowSource() = default;
  virtual std::size_t size() const = 0;
  virtual model::WorldState world(std::size_t index) const = 0;  // index < size()
  virtual int cycle(std::size_t index) const = 0;
  virtual std::vector<TimelineMark> marks() const = 0;
  virtual model::FieldGeometry geometry() const = 0;
  virtual model::PlayerTypes player_types() const = 0;
  // The server's ball and dash parameters the measuring tool uses (defaults: none known).
  virtual model::MotionParams motion_params() const { return {}; }
  // Changes whenever the contents change (a live append); cheap to call every frame.
  virtual std::size_t revision() const { return size(); }
};

// Hand-built worlds (tests, what-if scenes).
class WorldListSource final : public ShowSource {
 public:
  explicit WorldListSource(std::vector<model::WorldState> worlds,
                           model::FieldGeometry geometry = {}, model::PlayerTypes types = {})
      : worlds_(std::move(worlds)), geometry_(geometry), types_(std::move(types)) {}
  std::size_t size() const override { return worlds_.size(); }
  model::WorldState world(std::size_t i) const override { return worlds_.at(i); }
  int cycle(std::size_t i) const override { return worlds_.at(i).cycle; }
  std::vector<TimelineMark> marks() const override { return marks_; }
  model::FieldGeometry geometry() const override { return geometry_; }
  model::PlayerTypes player_types() const override { return types_; }
  void set_marks(std::vector<TimelineMark> marks) { marks_ = std::move(marks); }

 private:
  std::vector<model::WorldState> worlds_;
  model::FieldGeometry geometry_;
  model::PlayerTypes types_;
  std::vector<TimelineMark> marks_;
};

}  // namespace fieldlens::view
