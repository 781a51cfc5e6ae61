#include "tracker/drivers/source_registry.hpp"

#include <map>
#include <mutex>
#include <stdexcept>

#include "tracker/drivers/camera_registry.hpp"
#include "tracker/drivers/live_source.hpp"
#include "tracker/drivers/replay_source.hpp"

namespace tracker::drivers {

namespace {

struct SourceScheme {
  std::string usage;
  SourceFactory factory;
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, SourceScheme> schemes;
};

Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}

// Every scheme, sources and cameras, scheme -> usage line.
std::map<std::string, std::string> allSchemes() {
  std::map<std::string, std::string> out;
  for (const CameraScheme& s : cameraSchemes()) out[s.scheme] = s.usage;
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& [name, s] : r.schemes) out[name] = s.usage;
  return out;
}

std::string knownSchemes() {
  std::string out;
  for (const auto& [name, usage] : allSchemes()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

bool registerSourceScheme(const std::string& scheme, const std::string& usage,
                          SourceFactory factory) {
  for (const CameraScheme& s : cameraSchemes())
    if (s.scheme == scheme)
      throw std::logic_error("source scheme '" + scheme + "' is a camera scheme already");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (!r.schemes.emplace(scheme, SourceScheme{usage, std::move(factory)}).second)
    throw std::logic_error("source scheme '" + scheme + "' registered twice");
  return true;
}

std::vector<std::string> schemeUsages() {
  std::vector<std::string> out;
  for (const auto& [name, usage] : allSchemes()) out.push_back(usage);
  return out;
}

std::unique_ptr<EventSource> makeSource(const std::string& uri, const SourceOptions& options) {
  const size_t colon = uri.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == uri.size())
    throw DriverError("camera URI '" + uri +
                      "': expected SCHEME:TARGET (schemes: " + knownSchemes() + ")");
  const std::string scheme = uri.substr(0, colon), target = uri.substr(colon + 1);
  const std::map<std::string, std::string> known = allSchemes();
  if (!known.count(scheme))
    throw DriverError("camera URI '" + uri + "': unknown scheme '" + scheme +
                      "' (schemes: " + knownSchemes() + ")");
  SourceFactory factory;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.schemes.find(scheme);
    if (it != r.schemes.end()) factory = it->second.factory;
  }
  std::unique_ptr<EventSource> source;
  if (factory)
    source = factory(target, options);
  else if (!options.replay_path.empty())
    source = std::make_unique<ReplaySource>(makeCamera(uri, options.camera), options);
  else
    source = std::make_unique<LiveSource>(makeCamera(uri, options.camera), options);
  if (!options.record_path.empty())
    source = std::make_unique<RecordingSource>(std::move(source), options.record_path);
  return source;
}

}  // namespace tracker::drivers
