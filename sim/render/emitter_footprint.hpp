// Where a fixed MuJoCo camera can see the emitter geoms (material name "emit_*"): pixel
// rectangles that hold every emitter's bounding sphere as projected, so that the emitter
// pass can be rendered in those rectangles only (the rest of its frame is black).
#pragma once

#include <optional>
#include <vector>

#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include "sim/render/emitter_sphere.hpp"

namespace sim {

// Disjoint rectangles (top row first, inside `frame`) covering every emitter geom of
// `data` seen by camera `camera_id` rendering `frame` pixels, and its mirror image in every
// reflective plane or box top (material reflectance > 0, as MuJoCo renders reflections);
// empty: none in view. nullopt: only the whole frame is safe (an emitter or its image
// crosses the near plane, or an emitter is a plane). `is_emitter` is indexed by material id.
// `extra`: glowing spheres drawn besides the model's emitters (and mirrored like them).
std::optional<std::vector<cv::Rect>> emitterFootprint(const mjModel* model, const mjData* data,
                                                      int camera_id, cv::Size frame,
                                                      const std::vector<char>& is_emitter,
                                                      const std::vector<EmitterSphere>& extra = {});

}  // namespace sim
