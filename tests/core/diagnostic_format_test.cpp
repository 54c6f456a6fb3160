// The one diagnostic format, `path:line:col: error: message`, is one line per diagnostic.
#include <gtest/gtest.h>

#include "core/diagnostic.h"

namespace tamarin {
namespace {

TEST(DiagnosticFormat, AControlCharacterInAFileNameCannotSplitTheLine) {
    EXPECT_EQ(format_diagnostic(Diagnostic::error("ws/a\nb.frag", 3, 7, "expected ';'")),
              "ws/a\\nb.frag:3:7: error: expected ';'");
    EXPECT_EQ(format_diagnostic(Diagnostic::warning("x\r\t\x01.png", 0, 0, "odd")), "x\\r\\t\\x01.png: warning: odd");
    EXPECT_EQ(format_diagnostic(Diagnostic::error("ws/café.frag", 1, 1, "m")), "ws/café.frag:1:1: error: m");
}

}  // namespace
}  // namespace tamarin
