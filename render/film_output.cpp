#include "render/film_output.h"

#include "render/camera.h"

namespace liondance::render {

std::vector<ImageLayer> exr_layers(const Film& film, bool half) {
  std::vector<ImageLayer> layers;
  for (const FilmLayer& f : film.layers) {
    ImageLayer layer;
    const bool beauty = f.name == "beauty";
    layer.name = beauty ? std::string() : f.name;
    layer.channels = f.channels;
    layer.data = f.pixels.data();
    layer.colour = beauty || f.name == "albedo";
    const bool needs_float = f.name == "Z" || f.name == "P" || f.name == "samples";
    layer.type = half && !needs_float ? PixelType::kHalf : PixelType::kFloat;
    layers.push_back(std::move(layer));
  }
  return layers;
}

ExrCamera exr_camera(const Camera& camera, int width, int height) {
  CameraModel model(camera, width, height);
  // The renderer's camera looks down its -Z with +Y up; OpenEXR's looks down +z
  const Mat4& m = camera.camera_to_world;
  Vec3 right = normalize(m.vector({1, 0, 0})), up = normalize(m.vector({0, 1, 0}));
  Vec3 eye = model.position(), forward = model.forward();
  return exr_camera({eye.x, eye.y, eye.z}, {right.x, right.y, right.z}, {up.x, up.y, up.z},
                    {forward.x, forward.y, forward.z}, model.vertical_fov_radians(),
                    float(width) / float(height));
}

}  // namespace liondance::render
