#pragma once
// X errors reported on stderr and survived. Xlib's default handler prints a failed request and
// exits the process; a window can outlive most of them (a driver's XShmPutImage refused once, a
// window gone). The handler only records the error (an Xlib error handler must not send
// requests); report_x_errors() names it later, with the round trips that naming an extension's
// request needs.
#include <string>

namespace fieldlens::gui {

// Installs the handler for every display of the process (Xlib keeps one). Cheap, a pointer set:
// call it again after GLFW calls that may grab X errors, since GLFW 3.3 ends each of its own
// grabs with XSetErrorHandler(NULL), which puts back Xlib's exiting handler.
void catch_x_errors();

// One line a caught error on stderr, "fieldlens: X error BadValue (integer parameter out of
// range for operation) in MIT-SHM X_ShmPutImage (request 130.3), value 0x...; carrying on",
// and forgets them. Errors beyond the few kept are counted. Call it outside the handler, with
// the displays they came from still open.
void report_x_errors();

// The line report_x_errors() prints for one error (without "fieldlens: "): `error_text` as
// XGetErrorText gives it, `request_name` the request's name ("X_MapWindow", "MIT-SHM
// X_ShmPutImage"; empty when unknown).
std::string describe_x_error(const std::string& error_text, const std::string& request_name, int major_opcode,
                             int minor_opcode, unsigned long value);

}  // namespace fieldlens::gui
