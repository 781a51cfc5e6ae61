// EGL device platform: a context on the software device here that renders what it is told,
// clear errors for bad indices.
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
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

// RGBA8 pixels of the bound read framebuffer, row 0 at the bottom (GL order).
std::vector<std::array<uint8_t, 4>> readPixels(int width, int height) {
  std::vector<std::array<uint8_t, 4>> pixels(static_cast<size_t>(width * height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return pixels;
}

std::string rgba(const std::array<uint8_t, 4>& p) {
  return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) + "," +
         std::to_string(p[3]);
}

TEST(EglContext, ExplicitFirstDeviceRendersAKnownImage) {
  EglContext ctx(0);
  ASSERT_EQ(ctx.deviceIndex(), 0);
  ctx.makeCurrent();

  // The context's own 1x1 pbuffer: a clear reads back exactly.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, 1, 1);
  glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(rgba(readPixels(1, 1)[0]), "0,255,0,255");

  // An 8x8 offscreen target (as MuJoCo renders into its own FBO): cleared to 0.2/0.4/0.6,
  // then a red quad over the left half, drawn with the compatibility profile's fixed pipeline.
  constexpr int kSize = 8;
  GLuint fbo = 0, color = 0;
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kSize, kSize);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  glViewport(0, 0, kSize, kSize);
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);  // x in [-1, 0]: pixel columns 0-3 (centres at -0.875 ... -0.125)
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(0.0f, -1.0f);
  glVertex2f(0.0f, 1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
  const auto pixels = readPixels(kSize, kSize);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      // 0.2, 0.4, 0.6 of 255 are 51, 102, 153 exactly.
      const std::string want = x < kSize / 2 ? "255,0,0,255" : "51,102,153,255";
      EXPECT_EQ(rgba(pixels[static_cast<size_t>(y * kSize + x)]), want)
          << "pixel " << x << "," << y;
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteRenderbuffers(1, &color);
  glDeleteFramebuffers(1, &fbo);
}

TEST(EglContext, FirstIndexPastTheEndIsAnErrorNamingIt) {
  const int count = static_cast<int>(listEglDevices().size());
  try {
    EglContext ctx(count);
    FAIL() << "expected an exception for device " << count;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("EGL device " + std::to_string(count) + " requested"),
              std::string::npos)
        << e.what();
  }
  try {
    EglContext ctx(-2);
    FAIL() << "expected an exception for device -2";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("EGL device -2 requested"), std::string::npos) << e.what();
  }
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
    EXPECT_EQ(std::string(e.what()), "EGL device " + std::to_string(bogus) +
                                         " requested but only " + std::to_string(count) + " found");
  }
  EXPECT_THROW(EglContext(-5), std::runtime_error);
}

}  // namespace
}  // namespace sim
