#pragma once
#include "context/Context.hpp"
#include "gl/Debug.hpp"

#include <gtest/gtest.h>

namespace illum::test {

// The OSMesa context of a GL test process (made in main, before any test).
Context& context();

// Registers the environment that makes that context (called by the GL tests' main).
void installGlEnvironment();

// Base of every *GLTest: any GL error reported through KHR_debug during the test fails it.
class GLTest : public ::testing::Test {
protected:
  void SetUp() override { gl::resetErrorCount(); }
  void TearDown() override { EXPECT_EQ(gl::errorCount(), 0) << "GL error: " << gl::lastError(); }
};

}  // namespace illum::test
