// Camera drivers by URI scheme: `--camera SCHEME:TARGET`. The built-in schemes (v4l2,
// file) are always present; a driver compiled into the executable (tracker/app/*.cpp) adds
// its own with TRACKER_REGISTER_CAMERA at namespace scope:
//
//   TRACKER_REGISTER_CAMERA(hik, "hik:SERIAL  Hikrobot MVS camera by serial number",
//                           [](const std::string& target, const CameraOptions& o) {
//                             return std::make_unique<HikCamera>(target, o);
//                           });
//
// (Static registration needs the object file linked directly into the executable: a static
// library drops an object nobody references, so SDK drivers go in tracker/app/.)
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tracker/drivers/camera_driver.hpp"

namespace tracker::drivers {

using CameraFactory = std::function<std::unique_ptr<CameraDriver>(const std::string& target,
                                                                  const CameraOptions& options)>;

struct CameraScheme {
  std::string scheme;
  std::string usage;  // one line for --help: "SCHEME:TARGET  what it is"
  CameraFactory factory;
};

// Adds a scheme; throws std::logic_error when it is taken. Returns true (for static init).
bool registerCameraScheme(const std::string& scheme, const std::string& usage,
                          CameraFactory factory);

// Every registered scheme, sorted by name.
std::vector<CameraScheme> cameraSchemes();

// Splits "scheme:target" at the first ':'; throws DriverError naming the URI when there is
// no scheme, no target or the scheme is unknown (listing the known ones). Does not open.
std::unique_ptr<CameraDriver> makeCamera(const std::string& uri, const CameraOptions& options);

// The built-in drivers' factories (each defined in its driver_*.cpp).
std::unique_ptr<CameraDriver> makeV4l2Camera(const std::string& target,
                                             const CameraOptions& options);
std::unique_ptr<CameraDriver> makeFileCamera(const std::string& target,
                                             const CameraOptions& options);

}  // namespace tracker::drivers

#define TRACKER_CAMERA_CONCAT_INNER(a, b) a##b
#define TRACKER_CAMERA_CONCAT(a, b) TRACKER_CAMERA_CONCAT_INNER(a, b)
#define TRACKER_REGISTER_CAMERA(scheme, usage, factory)                         \
  static const bool TRACKER_CAMERA_CONCAT(tracker_camera_registered_, scheme) = \
      ::tracker::drivers::registerCameraScheme(#scheme, usage, factory)
