#include "pipeline/frame_check.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "core/fnv.h"

namespace liondance::pipeline {

std::vector<std::string> expected_channels(const shot::RenderInput& render) {
  std::vector<std::string> c{"R", "G", "B", "A"};
  for (const std::string& a : render.aovs) {
    if (a == "Z") c.push_back("Z");
    if (a == "albedo") c.push_back("albedo.R");
    if (a == "N") c.push_back("N.X");
    if (a == "P") c.push_back("P.X");
    if (a == "variance") c.push_back("variance.R");
    if (a == "samples") c.push_back("samples.Y");
  }
  return c;
}

FrameCheck check_frame(const std::filesystem::path& path, int width, int height,
                       const std::vector<std::string>& channels) {
  FrameCheck out;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    out.problem = "missing";
    return out;
  }
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    out.problem = "unreadable: " + OIIO::geterror();
    return out;
  }
  Fnv1a h;  // over every channel's float bits, part after part
  for (int part = 0; in->seek_subimage(part, 0); ++part) {
    const OIIO::ImageSpec& spec = in->spec();
    if (part == 0 && (spec.width != width || spec.height != height)) {
      out.problem = std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", expected " +
                    std::to_string(width) + "x" + std::to_string(height);
      return out;
    }
    std::vector<float> pixels(std::size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(part, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data())) {
      out.problem = "truncated or corrupt: " + in->geterror();
      return out;
    }
    h.add(pixels.data(), pixels.size() * sizeof(float));
  }
  // Channel names over every part.
  std::vector<std::string> names;
  for (int part = 0; in->seek_subimage(part, 0); ++part)
    for (const std::string& n : in->spec().channelnames)
      names.push_back(n);
  for (const std::string& c : channels)
    if (std::find(names.begin(), names.end(), c) == names.end()) {
      out.problem = "channel " + c + " missing";
      return out;
    }
  out.ok = true;
  out.pixel_hash = h.value();
  return out;
}

}  // namespace liondance::pipeline
