#include "agentlog/read_issue.h"

namespace agentlog {

std::string describe(const ReadIssue& issue) {
  std::string out = issue.file;
  if (issue.line != 0) {
    out += ':';
    out += std::to_string(issue.line);
  }
  out += " (byte ";
  out += std::to_string(issue.offset);
  out += "): ";
  out += issue.what;
  return out;
}

void IssueList::add(ReadIssue issue) {
  ++total_;
  if (kept_.size() < kMaxKept) kept_.push_back(std::move(issue));
}

}  // namespace agentlog
