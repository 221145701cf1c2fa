#include "render/film.h"

#include <algorithm>
#include <new>
#include <stdexcept>

#include "render/memory.h"

namespace liondance::render {

namespace {

// The layers of a film and their channels, in order (film.h).
struct LayerSpec {
  const char* name;
  std::vector<std::string> channels;
};
const std::vector<LayerSpec>& layer_specs() {
  static const std::vector<LayerSpec> kLayers{
      {"beauty", {"R", "G", "B", "A"}}, {"albedo", {"R", "G", "B"}},
      {"N", {"X", "Y", "Z"}},           {"Z", {"Z"}},
      {"P", {"X", "Y", "Z"}},           {"samples", {"Y"}},
      {"variance", {"R", "G", "B"}}};
  return kLayers;
}

}  // namespace

std::uint64_t Film::bytes(int width, int height) {
  std::uint64_t channels = 0;
  for (const LayerSpec& spec : layer_specs())
    channels += spec.channels.size();
  return std::uint64_t(std::max(width, 0)) * std::uint64_t(std::max(height, 0)) * channels *
         sizeof(float);
}

Film Film::make(int width, int height) {
  const std::uint64_t need = bytes(width, height);
  const auto too_large = [&](const std::string& why) {
    return OutOfMemoryError("a " + std::to_string(width) + "x" + std::to_string(height) +
                            " film would need " + format_bytes(need) + " of memory, " + why);
  };
  const std::uint64_t limit = memory_limit_bytes();
  if (need > limit)
    throw too_large("more than the " + format_bytes(limit) + " this process may use");
  Film film;
  film.width = width;
  film.height = height;
  try {
    for (const LayerSpec& spec : layer_specs()) {
      FilmLayer layer{spec.name, spec.channels, {}};
      layer.pixels.assign(size_t(width) * size_t(height) * layer.channels.size(), 0.0f);
      film.layers.push_back(std::move(layer));
    }
  } catch (const std::bad_alloc&) {
    throw too_large("and allocating it failed");
  }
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
