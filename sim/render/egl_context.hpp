// Headless OpenGL through the EGL device platform: no display, no window, no env vars.
// Works on Mesa's software device (llvmpipe) and on GPU vendors' EGL devices alike.
#pragma once

#include <string>
#include <vector>

namespace sim {

struct EglDeviceInfo {
  int index = 0;
  std::string extensions;  // the device's EGL extension string (e.g. EGL_MESA_device_software)
  std::string drm_file;    // DRM node when the device has one, else empty
  std::string vendor;      // EGL_VENDOR of its display, empty when it does not initialise
};

// Every EGL device the driver stack reports. Throws when device enumeration is unavailable.
std::vector<EglDeviceInfo> listEglDevices();
// One line per device, for `--list-devices` style output.
std::string describeEglDevices(const std::vector<EglDeviceInfo>& devices);

// An OpenGL (desktop, compatibility profile, as MuJoCo needs) context on one EGL device,
// current on the constructing thread. Non-copyable; the destructor destroys the context and
// its surface (the display itself stays initialised for the process, see egl_context.cpp).
class EglContext {
 public:
  static constexpr int kAutoDevice = -1;  // the first device that yields a working context

  explicit EglContext(int device_index = kAutoDevice);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes this context current on the calling thread (call before any GL / mjr_ work).
  void makeCurrent() const;
  int deviceIndex() const { return device_index_; }
  // GL_RENDERER / GL_VERSION strings of the context (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string glRenderer() const;
  std::string glVersion() const;

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  void* surface_ = nullptr;  // EGLSurface (a 1x1 pbuffer; MuJoCo renders into its own FBO)
  int device_index_ = -1;
};

}  // namespace sim
