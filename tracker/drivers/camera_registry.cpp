#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

#include "tracker/drivers/camera_registry.hpp"

namespace tracker::drivers {

namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, CameraScheme> schemes;
};

void addLocked(Registry& r, CameraScheme s) {
  if (r.schemes.count(s.scheme))
    throw std::logic_error("camera scheme '" + s.scheme + "' registered twice");
  r.schemes.emplace(s.scheme, std::move(s));
}

// Built-ins are added on first use (not by static initialisers, which a static library
// may drop), so they exist before any static registration from the executable runs.
Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry;
    addLocked(*reg, {"v4l2", "v4l2:/dev/videoN   UVC/V4L2 camera through OpenCV (CAP_V4L2)",
                     makeV4l2Camera});
    addLocked(*reg,
              {"file", "file:VIDEO         a recorded video, for offline replay with --replay LOG",
               makeFileCamera});
    return reg;
  }();
  return *r;
}

std::string knownSchemes(const Registry& r) {
  std::string out;
  for (const auto& [name, s] : r.schemes) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

bool registerCameraScheme(const std::string& scheme, const std::string& usage,
                          CameraFactory factory) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  addLocked(r, {scheme, usage, std::move(factory)});
  return true;
}

std::vector<CameraScheme> cameraSchemes() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<CameraScheme> out;
  for (const auto& [name, s] : r.schemes) out.push_back(s);
  return out;
}

std::unique_ptr<CameraDriver> makeCamera(const std::string& uri, const CameraOptions& options) {
  const size_t colon = uri.find(':');
  Registry& r = registry();
  CameraFactory factory;
  {
    std::lock_guard<std::mutex> lock(r.mutex);
    if (colon == std::string::npos || colon == 0 || colon + 1 == uri.size())
      throw DriverError("camera URI '" + uri +
                        "': expected SCHEME:TARGET (schemes: " + knownSchemes(r) + ")");
    const auto it = r.schemes.find(uri.substr(0, colon));
    if (it == r.schemes.end())
      throw DriverError("camera URI '" + uri + "': unknown scheme '" + uri.substr(0, colon) +
                        "' (schemes: " + knownSchemes(r) + ")");
    factory = it->second.factory;
  }
  return factory(uri.substr(colon + 1), options);
}

}  // namespace tracker::drivers
