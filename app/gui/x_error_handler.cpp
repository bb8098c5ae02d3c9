#include "app/gui/x_error_handler.h"

#include <X11/Xlib.h>

#include <array>
#include <cstdio>
#include <vector>

namespace fieldlens::gui {
namespace {

struct CaughtError {
  Display* display = nullptr;
  int error_code = 0, major = 0, minor = 0;
  unsigned long value = 0;
  std::array<char, 160> text{};  // XGetErrorText's, read in the handler (it sends no request)
};

// Main thread only: Xlib calls the handler on the thread whose request failed, and only the
// window's thread talks to X.
std::array<CaughtError, 8> g_caught;
std::size_t g_caught_count = 0;
unsigned long g_dropped = 0;

int remember(Display* display, XErrorEvent* event) {
  if (g_caught_count == g_caught.size()) {
    ++g_dropped;
    return 0;
  }
  CaughtError& e = g_caught[g_caught_count++];
  e.display = display;
  e.error_code = event->error_code;
  e.major = event->request_code;
  e.minor = event->minor_code;
  e.value = event->resourceid;
  XGetErrorText(display, event->error_code, e.text.data(), static_cast<int>(e.text.size()));
  return 0;  // carry on
}

// An extension's name from its major opcode: XQueryExtension for each one the server lists
// (only when an error named it, so the round trips do not matter).
struct ExtensionName {
  Display* display;
  int major;
  std::string name;
};
std::string extension_name(Display* display, int major) {
  static std::vector<ExtensionName> known;
  for (const ExtensionName& k : known)
    if (k.display == display && k.major == major) return k.name;
  std::string found;
  int count = 0;
  if (char** names = XListExtensions(display, &count)) {
    for (int i = 0; i < count && found.empty(); ++i) {
      int opcode = 0, first_event = 0, first_error = 0;
      if (XQueryExtension(display, names[i], &opcode, &first_event, &first_error) && opcode == major) found = names[i];
    }
    XFreeExtensionList(names);
  }
  known.push_back({display, major, found});
  return found;
}

std::string database_text(Display* display, const std::string& key) {
  char text[128] = {};
  XGetErrorDatabaseText(display, "XRequest", key.c_str(), "", text, sizeof text);
  return text;
}

// "X_MapWindow", "MIT-SHM X_ShmPutImage", "MIT-SHM" (a request the error database lacks), or "".
std::string request_name(Display* display, int major, int minor) {
  if (major < 128) return database_text(display, std::to_string(major));
  const std::string extension = extension_name(display, major);
  if (extension.empty()) return "";
  const std::string request = database_text(display, extension + "." + std::to_string(minor));
  return request.empty() ? extension : extension + " " + request;
}

}  // namespace

void catch_x_errors() { XSetErrorHandler(remember); }

void report_x_errors() {
  if (g_caught_count == 0 && g_dropped == 0) return;
  // Copied first: naming sends requests, whose own errors would land in g_caught meanwhile.
  const std::array<CaughtError, 8> caught = g_caught;
  const std::size_t count = g_caught_count;
  const unsigned long dropped = g_dropped;
  g_caught_count = 0;
  g_dropped = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const CaughtError& e = caught[i];
    const std::string line =
        describe_x_error(e.text.data(), request_name(e.display, e.major, e.minor), e.major, e.minor, e.value);
    std::fprintf(stderr, "fieldlens: %s\n", line.c_str());
  }
  if (dropped > 0) std::fprintf(stderr, "fieldlens: %lu more X errors\n", dropped);
}

std::string describe_x_error(const std::string& error_text, const std::string& request_name, int major_opcode,
                             int minor_opcode, unsigned long value) {
  char opcode[32];
  if (major_opcode < 128) std::snprintf(opcode, sizeof opcode, "request %d", major_opcode);
  else std::snprintf(opcode, sizeof opcode, "request %d.%d", major_opcode, minor_opcode);
  char value_text[32];
  std::snprintf(value_text, sizeof value_text, "0x%lx", value);
  return "X error " + (error_text.empty() ? std::string("(unknown)") : error_text) + " in " +
         (request_name.empty() ? std::string() : request_name + " ") + "(" + opcode + "), value " + value_text +
         "; carrying on";
}

}  // namespace fieldlens::gui
