#pragma once
// The renderer's Film and Camera as EXR output: layers and camera matrices for write_exr.

#include <vector>

#include "render/exr_output.h"
#include "render/film.h"
#include "render/scene.h"

namespace liondance::render {

// The film's layers as EXR layers pointing into `film` (which must outlive them). "beauty" is
// written as the bare R, G, B, A; albedo and beauty are colour layers, the rest data. With
// `half`, beauty, albedo, N and variance are half floats; Z, P and samples stay 32-bit floats
// (depth and positions need the precision, and half counts are exact only up to 2048).
std::vector<ImageLayer> exr_layers(const Film& film, bool half);

// worldToCamera / worldToNDC of the renderer's camera for a width x height image.
ExrCamera exr_camera(const Camera& camera, int width, int height);

}  // namespace liondance::render
