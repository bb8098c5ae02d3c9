#include "app/view/belief_errors.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>

namespace fieldlens::view {
namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();

float distance(const model::Vec2& a, const model::Vec2& b) { return static_cast<float>((a - b).norm()); }

void player_errors(const std::vector<agentlog::PlayerBelief>& beliefs, const model::WorldState& truth,
                   model::Side side, bool mates, BeliefErrors& out) {
  for (const agentlog::PlayerBelief& b : beliefs) {
    if (b.unum < 1 || b.unum > model::kMaxPlayersPerSide) continue;
    const model::Player& p = truth.player(side, b.unum);
    if (!p.on_pitch()) continue;
    out[static_cast<std::size_t>(mates ? belief_teammate(b.unum) : belief_opponent(b.unum))] = distance(b.pos, p.position);
  }
}

}  // namespace

int belief_teammate(int unum) { return 1 + unum; }
int belief_opponent(int unum) { return 1 + model::kMaxPlayersPerSide + unum; }

std::string belief_object_name(int object) {
  if (object == kBeliefSelf) return "self";
  if (object == kBeliefBall) return "ball";
  if (object >= 2 && object < 2 + model::kMaxPlayersPerSide) return "teammate " + std::to_string(object - 1);
  return "opponent " + std::to_string(object - 1 - model::kMaxPlayersPerSide);
}

BeliefErrors belief_errors(const agentlog::DebugView& belief, const model::WorldState& truth, model::PlayerRef self) {
  BeliefErrors out;
  out.fill(kNone);
  const model::Player& me = truth.player(self.side, self.unum);
  if (belief.self && me.on_pitch()) out[kBeliefSelf] = distance(belief.self->pos, me.position);
  if (belief.ball) out[kBeliefBall] = distance(belief.ball->pos, truth.ball.position);
  player_errors(belief.teammates, truth, self.side, true, out);
  player_errors(belief.opponents, truth, model::opponent(self.side), false, out);
  return out;
}

BeliefSummary summarize(const std::vector<BeliefErrorRow>& rows, int object) {
  BeliefSummary s;
  std::vector<const BeliefErrorRow*> with;
  for (const BeliefErrorRow& r : rows)
    if (!std::isnan(r.error[static_cast<std::size_t>(object)])) with.push_back(&r);
  s.samples = with.size();
  if (with.empty()) return s;
  const auto o = static_cast<std::size_t>(object);
  std::stable_sort(with.begin(), with.end(),
                   [o](const BeliefErrorRow* a, const BeliefErrorRow* b) { return a->error[o] < b->error[o]; });
  const auto rank = [&](double q) {  // nearest rank: the ceil(q n)-th smallest
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(with.size())));
    return static_cast<double>(with[std::max<std::size_t>(k, 1) - 1]->error[o]);
  };
  s.median = rank(0.5);
  s.p90 = rank(0.9);
  s.worst = with.back()->error[o];
  for (std::size_t i = 0; i < std::min(kWorstShown, with.size()); ++i) s.worst_rows.push_back(*with[with.size() - 1 - i]);
  return s;
}

namespace {
std::size_t column_of(int cycle, int first, int last, int columns) {
  if (last <= first || columns <= 1) return 0;
  const double t = static_cast<double>(cycle - first) / (last - first);
  return std::min(static_cast<std::size_t>(columns - 1), static_cast<std::size_t>(t * (columns - 1) + 0.5));
}
}  // namespace

std::vector<float> belief_strip_columns(const std::vector<BeliefErrorRow>& rows, int object, int columns) {
  std::vector<float> out(columns > 0 ? static_cast<std::size_t>(columns) : 0, kNone);
  if (out.empty() || rows.empty()) return out;
  const int first = rows.front().cycle, last = rows.back().cycle;
  for (const BeliefErrorRow& r : rows) {
    const float e = r.error[static_cast<std::size_t>(object)];
    if (std::isnan(e)) continue;
    float& col = out[column_of(r.cycle, first, last, columns)];
    if (std::isnan(col) || e > col) col = e;
  }
  return out;
}

const BeliefErrorRow& row_at_column(const std::vector<BeliefErrorRow>& rows, int column, int columns) {
  const int first = rows.front().cycle, last = rows.back().cycle;
  const double t = columns <= 1 ? 0.0 : std::clamp(static_cast<double>(column) / (columns - 1), 0.0, 1.0);
  const double cycle = first + t * (last - first);
  const auto it = std::lower_bound(rows.begin(), rows.end(), cycle,
                                   [](const BeliefErrorRow& r, double c) { return r.cycle < c; });
  if (it == rows.end()) return rows.back();
  if (it != rows.begin() && cycle - std::prev(it)->cycle < it->cycle - cycle) return *std::prev(it);
  return *it;
}

BeliefErrorSeries::BeliefErrorSeries(std::shared_ptr<const AgentMind> mind, std::shared_ptr<const ShowSource> source,
                                     model::PlayerRef player)
    : mind_(std::move(mind)), source_(std::move(source)), player_(player) {
  worker_ = std::thread([this] {
    std::vector<BeliefErrorRow> rows;
    const std::size_t n = source_->size();
    std::optional<int> last;
    for (std::size_t i = 0; i < n && !stop_.load(std::memory_order_relaxed); ++i) {
      const int cycle = source_->cycle(i);
      if (last && cycle <= *last) continue;  // the cycle's first show only
      last = cycle;
      const auto belief = mind_->belief(player_, cycle);
      if (!belief) continue;
      rows.push_back({cycle, i, belief_errors(*belief, source_->world(i), player_)});
    }
    rows_ = std::move(rows);
    done_.store(true, std::memory_order_release);
  });
}

BeliefErrorSeries::~BeliefErrorSeries() {
  stop_ = true;
  if (worker_.joinable()) worker_.join();
}

const std::vector<BeliefErrorRow>& BeliefErrorSeries::rows() const {
  static const std::vector<BeliefErrorRow> none;
  return done() ? rows_ : none;
}

bool BeliefErrorSeries::wait(int timeout_ms) const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace fieldlens::view
