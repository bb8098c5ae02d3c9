#pragma once
// Opens a folder of agent files off the UI thread (load_agent_mind on a thread of its own),
// with its progress; the window polls it once a frame and takes the result when it is done.
#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "app/view/agent_mind.h"

namespace fieldlens::view {

class AgentMindLoader {
 public:
  ~AgentMindLoader();
  // Starts opening `folder` (a load still running is waited for first).
  void start(std::string folder, std::array<std::string, 2> teams);
  bool loading() const;
  // "opening agent logs 12/44" while loading, else "".
  std::string status_line() const;
  // Once done: the mind opened (null on failure, with take_error()); nothing while loading or
  // when taken already.
  std::optional<std::shared_ptr<const AgentMind>> take();
  std::optional<std::string> take_error();

 private:
  void join();
  std::thread worker_;
  std::shared_ptr<AgentLoadProgress> progress_;
  mutable std::mutex mutex_;
  bool running_ = false, finished_ = false;
  std::shared_ptr<const AgentMind> result_;
  std::optional<std::string> error_;
};

}  // namespace fieldlens::view
