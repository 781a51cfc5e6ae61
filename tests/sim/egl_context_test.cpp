// EGL device platform: a context on the software device here, clear errors for bad indices.
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sim/render/egl_context.hpp"

namespace sim {
namespace {

TEST(EglContext, ListsAtLeastOneDevice) {
  const auto devices = listEglDevices();
  ASSERT_GE(devices.size(), 1u);
  EXPECT_EQ(devices[0].index, 0);
  const std::string text = describeEglDevices(devices);
  EXPECT_NE(text.find("0: vendor="), std::string::npos) << text;
}

TEST(EglContext, AutoDeviceGivesDesktopGlContext) {
  EglContext ctx;
  EXPECT_GE(ctx.deviceIndex(), 0);
  EXPECT_FALSE(ctx.glRenderer().empty());
  // Desktop GL version strings start with a digit ("4.5 (Compatibility Profile) Mesa ..."),
  // OpenGL ES ones with "OpenGL ES".
  const std::string version = ctx.glVersion();
  ASSERT_FALSE(version.empty());
  EXPECT_TRUE(version[0] >= '1' && version[0] <= '9') << version;
}

TEST(EglContext, ExplicitFirstDeviceWorks) {
  EglContext ctx(0);
  EXPECT_EQ(ctx.deviceIndex(), 0);
}

TEST(EglContext, TwoContextsOnOneDeviceCoexist) {
  // Both share one EGLDisplay; destroying the first must not terminate the second.
  auto first = std::make_unique<EglContext>(0);
  EglContext second(0);
  first.reset();
  EXPECT_FALSE(second.glRenderer().empty());
}

TEST(EglContext, BogusDeviceIndexIsAClearError) {
  const int count = static_cast<int>(listEglDevices().size());
  const int bogus = count + 6;
  try {
    EglContext ctx(bogus);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "EGL device " + std::to_string(bogus) + " requested but only " +
                                         std::to_string(count) + " found");
  }
  EXPECT_THROW(EglContext(-5), std::runtime_error);
}

}  // namespace
}  // namespace sim
