#pragma once
#include <optional>
#include <string>

namespace model {

struct PenaltyScore {
  int scored = 0;
  int missed = 0;
  bool operator==(const PenaltyScore&) const = default;
};

struct Team {
  std::string name;  // empty while no team connected ("null" on the wire)
  int score = 0;
  std::optional<PenaltyScore> penalties;  // only once a penalty was taken

  bool operator==(const Team&) const = default;
};

}  // namespace model
