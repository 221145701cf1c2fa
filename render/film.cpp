#include "render/film.h"

#include <stdexcept>

namespace liondance::render {

Film Film::make(int width, int height) {
  Film film;
  film.width = width;
  film.height = height;
  const auto add = [&](std::string name, std::vector<std::string> channels) {
    FilmLayer layer{std::move(name), std::move(channels), {}};
    layer.pixels.assign(size_t(width) * size_t(height) * layer.channels.size(), 0.0f);
    film.layers.push_back(std::move(layer));
  };
  add("beauty", {"R", "G", "B", "A"});
  add("albedo", {"R", "G", "B"});
  add("N", {"X", "Y", "Z"});
  add("Z", {"Z"});
  add("P", {"X", "Y", "Z"});
  add("samples", {"Y"});
  add("variance", {"R", "G", "B"});
  return film;
}

FilmLayer* Film::find(std::string_view name) {
  for (FilmLayer& layer : layers)
    if (layer.name == name) return &layer;
  return nullptr;
}

const FilmLayer* Film::find(std::string_view name) const {
  for (const FilmLayer& layer : layers)
    if (layer.name == name) return &layer;
  return nullptr;
}

FilmLayer& Film::layer(std::string_view name) {
  if (FilmLayer* found = find(name)) return *found;
  throw std::out_of_range("Film: no layer named '" + std::string(name) + "'");
}

const FilmLayer& Film::layer(std::string_view name) const {
  if (const FilmLayer* found = find(name)) return *found;
  throw std::out_of_range("Film: no layer named '" + std::string(name) + "'");
}

}  // namespace liondance::render
