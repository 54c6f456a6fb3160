// The driver-log parser maps each driver's line format to file, line and column, and turns
// every other line, however long or odd, into a message: never an exception or a crash.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gl/info_log.h"

namespace tamarin::gl {
namespace {

const std::vector<std::string> k_files{"shader.frag", "common.glsl"};

TEST(InfoLog, EachDriverFormatNamesFileLineAndColumn) {
    const Diagnostics d = parse_info_log(
        "0:12(5): error: `foo' undeclared\n"
        "1(7) : warning C7050: \"x\" might be used before being initialized\n"
        "ERROR: 1:3: 'bar' : undeclared identifier\n"
        "ERROR: 0:1: compilation terminated.\n"  // glslang's last line: no diagnostic
        "error: linking failed\n"
        "something else entirely\n",
        k_files, "program");
    ASSERT_EQ(d.items().size(), 5u);
    const auto& mesa = d.items()[0];
    EXPECT_EQ(mesa.file, "shader.frag");
    EXPECT_EQ(mesa.line, 12);
    EXPECT_EQ(mesa.column, 5);
    EXPECT_EQ(mesa.message, "`foo' undeclared");
    const auto& nvidia = d.items()[1];
    EXPECT_EQ(nvidia.severity, Severity::warning);
    EXPECT_EQ(nvidia.file, "common.glsl");
    EXPECT_EQ(nvidia.line, 7);
    EXPECT_EQ(nvidia.message, "C7050: \"x\" might be used before being initialized");
    const auto& amd = d.items()[2];
    EXPECT_EQ(amd.file, "common.glsl");
    EXPECT_EQ(amd.line, 3);
    EXPECT_EQ(amd.message, "'bar' : undeclared identifier");
    EXPECT_EQ(d.items()[3].file, "program");
    EXPECT_EQ(d.items()[3].message, "linking failed");
    EXPECT_EQ(d.items()[4].message, "something else entirely");
}

// Found by fuzz_info_log: std::stoul threw out_of_range on a 68-digit source-string number and
// the uncaught exception aborted the host.
TEST(InfoLog, NumbersTooLargeForAnyFileOrLineAreKeptAsTheMessage) {
    const std::string huge_string = std::string(66, '4') + "0:12(5): error: `foo4e' rp";
    const std::string huge_line = "0:99999999999(5): error: x";
    const std::string huge_nvidia = "0(99999999999) : error C0000: x";
    const Diagnostics d = parse_info_log(huge_string + "\n" + huge_line + "\n" + huge_nvidia, k_files, "program");
    ASSERT_EQ(d.items().size(), 3u);
    // A string number past every file is the fallback file, as a small one past the list is.
    EXPECT_EQ(d.items()[0].file, "program");
    EXPECT_EQ(d.items()[0].line, 0);
    EXPECT_EQ(d.items()[1].message, huge_line);
    EXPECT_EQ(d.items()[1].line, 0);
    EXPECT_EQ(d.items()[2].message, huge_nvidia);
}

// std::regex recursed per character and overflowed the stack at about 100,000 characters; a
// driver echoes an identifier of that length back from a shader line within the 256 KiB limit.
TEST(InfoLog, ALineOfAQuarterMegabyteIsParsed) {
    const std::string identifier(256 * 1024, 'x');
    const Diagnostics d = parse_info_log("0:3(1): error: `" + identifier + "' undeclared\nerror: " + identifier,
                                         k_files, "program");
    ASSERT_EQ(d.items().size(), 2u);
    EXPECT_EQ(d.items()[0].line, 3);
    EXPECT_EQ(d.items()[0].message, "`" + identifier + "' undeclared");
    EXPECT_EQ(d.items()[1].message, identifier);
}

}  // namespace
}  // namespace tamarin::gl

// A GL error raised while drawing is reported by name, not as a bare number.
TEST(GlErrorName, KnownErrorsAreNamedWithTheirCode) {
    EXPECT_EQ(tamarin::gl::error_name(0x0502), "GL_INVALID_OPERATION (0x0502)");
    EXPECT_EQ(tamarin::gl::error_name(0x0506), "GL_INVALID_FRAMEBUFFER_OPERATION (0x0506)");
    EXPECT_EQ(tamarin::gl::error_name(0x0505), "GL_OUT_OF_MEMORY (0x0505)");
    EXPECT_EQ(tamarin::gl::error_name(0x1234), "an unknown error (0x1234)");
}
