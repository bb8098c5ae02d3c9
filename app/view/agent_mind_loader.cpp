#include "app/view/agent_mind_loader.h"

namespace fieldlens::view {

AgentMindLoader::~AgentMindLoader() { join(); }

void AgentMindLoader::join() {
  if (worker_.joinable()) worker_.join();
}

void AgentMindLoader::start(std::string folder, std::array<std::string, 2> teams) {
  join();
  progress_ = std::make_shared<AgentLoadProgress>();
  {
    const std::lock_guard lock(mutex_);
    running_ = true;
    finished_ = false;
    result_.reset();
    error_.reset();
  }
  worker_ = std::thread([this, folder = std::move(folder), teams = std::move(teams), progress = progress_] {
    std::string error;
    auto mind = load_agent_mind(folder, teams, error, progress.get());
    const std::lock_guard lock(mutex_);
    result_ = std::move(mind);
    if (!result_) error_ = std::move(error);
    running_ = false;
    finished_ = true;
  });
}

bool AgentMindLoader::loading() const {
  const std::lock_guard lock(mutex_);
  return running_;
}

std::string AgentMindLoader::status_line() const {
  if (!loading() || !progress_) return "";
  return "opening agent logs " + std::to_string(progress_->done.load()) + "/" + std::to_string(progress_->total.load());
}

std::optional<std::shared_ptr<const AgentMind>> AgentMindLoader::take() {
  const std::lock_guard lock(mutex_);
  if (!finished_) return std::nullopt;
  finished_ = false;
  return std::move(result_);
}

std::optional<std::string> AgentMindLoader::take_error() {
  const std::lock_guard lock(mutex_);
  std::optional<std::string> e;
  e.swap(error_);
  return e;
}

}  // namespace fieldlens::view
