#pragma once
// The game5_debug fixture for the agentlog tests: paths and the unpacked text of a file, read
// with zlib here (not through the reader under test).
#include <string>
#include <vector>

namespace agentlog_test {

std::string fixture_dir();              // .../game5_debug
bool fixture_present();
std::string gunzip_file(const std::string& path);  // empty when unreadable
std::vector<std::string> players();     // "HeliosL-1" ... "HeliosR-11"
std::vector<std::string> split_lines(const std::string& text);  // without '\n'; a last partial line kept
// Every datagram of game5_debugserver.bin.gz ([uint32 LE length][bytes] records), in order;
// empty when the capture is absent or cut.
std::vector<std::string> debug_server_datagrams();

}  // namespace agentlog_test
