#pragma once
// A frame against its golden PNG (tests/golden/NAME.png), for the app_render_tests.
#include <string>

#include "app/headless/image.h"

namespace fieldlens {

enum class WhenAbsent { Fail, Write };

// `actual` must match the golden within kChannelTolerance per channel on all but kMaxDifferingShare
// of its pixels (test_support.h); when it does not, NAME.actual.png and NAME.diff.png are written
// beside the tests and the test fails. FIELDLENS_UPDATE_GOLDENS=1 rewrites the golden instead;
// WhenAbsent::Write writes a missing golden (look at it) rather than failing.
void check_golden(const std::string& name, const headless::Image& actual, WhenAbsent absent = WhenAbsent::Fail);

}  // namespace fieldlens
