#include "sim/render/egl_context.hpp"

#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

namespace sim {
namespace {

struct EglDeviceApi {
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
};

const EglDeviceApi& deviceApi() {
  static const EglDeviceApi api = [] {
    EglDeviceApi a;
    a.queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    a.queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    a.getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    return a;
  }();
  if (!api.queryDevices || !api.getPlatformDisplay) {
    throw std::runtime_error(
        "EGL: eglQueryDevicesEXT / eglGetPlatformDisplayEXT unavailable "
        "(the EGL library lacks EGL_EXT_device_enumeration or EGL_EXT_platform_device)");
  }
  return api;
}

std::vector<EGLDeviceEXT> queryDevices() {
  const EglDeviceApi& api = deviceApi();
  EGLint count = 0;
  if (!api.queryDevices(0, nullptr, &count))
    throw std::runtime_error("EGL: eglQueryDevicesEXT failed");
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  if (count > 0 && !api.queryDevices(count, devices.data(), &count)) {
    throw std::runtime_error("EGL: eglQueryDevicesEXT failed");
  }
  devices.resize(static_cast<size_t>(count));
  return devices;
}

// The same device always yields the same EGLDisplay, shared by every context on it. Displays
// are initialised once and stay initialised for the life of the process: eglTerminate would
// destroy other users' contexts, and it unloads Mesa's driver, after which the driver's
// internal allocations show up as unattributable leaks under LeakSanitizer.
std::mutex g_display_mutex;
std::set<EGLDisplay> g_initialized_displays;

EGLDisplay acquireDisplay(EGLDeviceEXT device) {
  EGLDisplay display = deviceApi().getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
  if (display == EGL_NO_DISPLAY) return EGL_NO_DISPLAY;
  std::lock_guard<std::mutex> lock(g_display_mutex);
  if (g_initialized_displays.count(display) == 0) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return EGL_NO_DISPLAY;
    g_initialized_displays.insert(display);
  }
  return display;
}

std::string errorName(EGLint code) {
  std::ostringstream s;
  s << "0x" << std::hex << code;
  return s.str();
}

struct CreatedContext {
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
};

// Desktop-GL context plus a 1x1 pbuffer on an initialised display; empty result on failure
// (with the reason in *why).
CreatedContext createContext(EGLDisplay display, std::string* why) {
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_RED_SIZE,
                                   8,
                                   EGL_GREEN_SIZE,
                                   8,
                                   EGL_BLUE_SIZE,
                                   8,
                                   EGL_ALPHA_SIZE,
                                   8,
                                   EGL_DEPTH_SIZE,
                                   24,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &num_configs) || num_configs < 1) {
    *why = "no EGL config with pbuffer + desktop OpenGL + RGBA8/depth24";
    return {};
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    *why = "eglBindAPI(EGL_OPENGL_API) failed: " + errorName(eglGetError());
    return {};
  }
  CreatedContext out;
  out.context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (out.context == EGL_NO_CONTEXT) {
    *why = "eglCreateContext failed: " + errorName(eglGetError());
    return {};
  }
  const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
  out.surface = eglCreatePbufferSurface(display, config, pbuffer_attribs);
  if (out.surface == EGL_NO_SURFACE) {
    *why = "eglCreatePbufferSurface failed: " + errorName(eglGetError());
    eglDestroyContext(display, out.context);
    return {};
  }
  if (!eglMakeCurrent(display, out.surface, out.surface, out.context)) {
    *why = "eglMakeCurrent failed: " + errorName(eglGetError());
    eglDestroySurface(display, out.surface);
    eglDestroyContext(display, out.context);
    return {};
  }
  return out;
}

}  // namespace

std::vector<EglDeviceInfo> listEglDevices() {
  const EglDeviceApi& api = deviceApi();
  std::vector<EglDeviceInfo> infos;
  const std::vector<EGLDeviceEXT> devices = queryDevices();
  for (size_t i = 0; i < devices.size(); ++i) {
    EglDeviceInfo info;
    info.index = static_cast<int>(i);
    if (api.queryDeviceString) {
      const char* ext = api.queryDeviceString(devices[i], EGL_EXTENSIONS);
      if (ext) info.extensions = ext;
      if (info.extensions.find("EGL_EXT_device_drm") != std::string::npos) {
        const char* drm = api.queryDeviceString(devices[i], EGL_DRM_DEVICE_FILE_EXT);
        if (drm) info.drm_file = drm;
      }
    }
    EGLDisplay display = acquireDisplay(devices[i]);
    if (display != EGL_NO_DISPLAY) {
      const char* vendor = eglQueryString(display, EGL_VENDOR);
      if (vendor) info.vendor = vendor;
    }
    infos.push_back(info);
  }
  return infos;
}

std::string describeEglDevices(const std::vector<EglDeviceInfo>& devices) {
  std::ostringstream s;
  for (const EglDeviceInfo& d : devices) {
    s << d.index << ": vendor=" << (d.vendor.empty() ? "(display does not initialise)" : d.vendor);
    if (!d.drm_file.empty()) s << " drm=" << d.drm_file;
    s << " extensions=" << (d.extensions.empty() ? "(none)" : d.extensions) << "\n";
  }
  return s.str();
}

EglContext::EglContext(int device_index) {
  const std::vector<EGLDeviceEXT> devices = queryDevices();
  if (devices.empty()) throw std::runtime_error("EGL: no EGL devices found");
  if (device_index != kAutoDevice &&
      (device_index < 0 || device_index >= static_cast<int>(devices.size()))) {
    std::ostringstream s;
    s << "EGL device " << device_index << " requested but only " << devices.size() << " found";
    throw std::runtime_error(s.str());
  }
  const int first = device_index == kAutoDevice ? 0 : device_index;
  const int last =
      device_index == kAutoDevice ? static_cast<int>(devices.size()) - 1 : device_index;
  std::string failures;
  for (int i = first; i <= last; ++i) {
    EGLDisplay display = acquireDisplay(devices[static_cast<size_t>(i)]);
    if (display == EGL_NO_DISPLAY) {
      failures += "\n  device " + std::to_string(i) + ": display does not initialise";
      continue;
    }
    std::string why;
    CreatedContext created = createContext(display, &why);
    if (created.context == EGL_NO_CONTEXT) {
      failures += "\n  device " + std::to_string(i) + ": " + why;
      continue;
    }
    display_ = display;
    context_ = created.context;
    surface_ = created.surface;
    device_index_ = i;
    return;
  }
  throw std::runtime_error("EGL: no usable OpenGL context" + failures);
}

EglContext::~EglContext() {
  if (!display_) return;
  EGLDisplay display = static_cast<EGLDisplay>(display_);
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_)) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroySurface(display, static_cast<EGLSurface>(surface_));
  eglDestroyContext(display, static_cast<EGLContext>(context_));
}

void EglContext::makeCurrent() const {
  EGLDisplay display = static_cast<EGLDisplay>(display_);
  EGLSurface surface = static_cast<EGLSurface>(surface_);
  if (!eglMakeCurrent(display, surface, surface, static_cast<EGLContext>(context_))) {
    throw std::runtime_error("EGL: eglMakeCurrent failed: " + errorName(eglGetError()));
  }
}

namespace {
std::string glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : std::string();
}
}  // namespace

std::string EglContext::glRenderer() const {
  makeCurrent();
  return glString(GL_RENDERER);
}

std::string EglContext::glVersion() const {
  makeCurrent();
  return glString(GL_VERSION);
}

}  // namespace sim
