// How messages spell numbers and paths, and how text is quoted into JSON and TOML files.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/diagnostic.h"
#include "core/quoted_string.h"

namespace tamarin {
namespace {

namespace fs = std::filesystem;

TEST(NumberText, IntegersAsWritten) {
    EXPECT_EQ(number_text(1.0), "1");
    EXPECT_EQ(number_text(-2147483648.0), "-2147483648");
    EXPECT_EQ(number_text(4294967295.0), "4294967295");
    EXPECT_EQ(number_text(4294967296.0), "4294967296");
}

TEST(NumberText, ShortestTextThatReadsBackTheSameNumber) {
    EXPECT_EQ(number_text(0.1), "0.1");   // not 0.10000000000000001
    EXPECT_EQ(number_text(2.5), "2.5");
    const double third = 1.0 / 3.0;
    EXPECT_EQ(std::stod(number_text(third)), third);  // not 0.333333
    EXPECT_EQ(number_text(1e300), "1e+300");
}

TEST(NumberText, NonFiniteValuesAreNamed) {
    EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(number_text(std::nan("")), "nan");
}

TEST(DisplayPath, InsideTheWorkingFolderRelative) {
    EXPECT_EQ(display_path(fs::current_path() / "shaders" / "a.frag"), (fs::path("shaders") / "a.frag").string());
}

TEST(DisplayPath, OutsideTheWorkingFolderAbsolute) {
    const fs::path outside = fs::current_path().root_path() / "nowhere_tamarin_test" / "a.frag";
    if (fs::current_path() == fs::current_path().root_path()) GTEST_SKIP() << "run from /";
    EXPECT_EQ(display_path(outside), outside.string());
}

TEST(QuotedString, EscapesWhatJsonAndTomlBasicStringsNeed) {
    EXPECT_EQ(quoted_string("plain"), "\"plain\"");
    EXPECT_EQ(quoted_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(quoted_string("l1\nl2\tx\ry"), "\"l1\\nl2\\tx\\ry\"");
    EXPECT_EQ(quoted_string(std::string("\x01", 1)), "\"\\u0001\"");
    EXPECT_EQ(quoted_string("ü"), "\"ü\"");  // UTF-8 passes through
}

}  // namespace
}  // namespace tamarin
