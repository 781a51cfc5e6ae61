// A glowing sphere that is not a model geom (our own tracer projectiles): drawn by the
// emitter pass as an emitter of colour `rgb` x `emission` (like an "emit_*" material's
// rgba and emission) and counted in the emitter footprint.
#pragma once

#include <array>

namespace sim {

struct EmitterSphere {
  std::array<double, 3> center{};  // m, world
  double radius = 0.0;             // m
  std::array<double, 3> rgb{};     // colour in [0, 1]
  double emission = 0.0;           // radiance relative to camera.sensor.led_radiance
};

}  // namespace sim
