// One headless context per test suite, current before every test: compatibility profile by
// default (it runs the thesis's GLSL 1.10 and the library's 4.50 alike), or core where a test
// is about what a core context refuses.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "platform/gl_backend.h"

namespace tamarin::testing {

template <GlProfile Profile>
class HeadlessGlOf : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        GlContextRequest request;
        request.profile = Profile;
        auto backend = create_headless_backend(request);
        ASSERT_TRUE(backend.ok()) << format_diagnostic(backend.error());
        backend_slot() = std::move(*backend);
    }
    static void TearDownTestSuite() { backend_slot().reset(); }
    void SetUp() override {
        ASSERT_NE(backend_slot(), nullptr);
        backend_slot()->make_current();
    }

private:
    static std::unique_ptr<GlBackend>& backend_slot() {
        static std::unique_ptr<GlBackend> backend;
        return backend;
    }
};

using HeadlessGl = HeadlessGlOf<GlProfile::compatibility>;

}  // namespace tamarin::testing
