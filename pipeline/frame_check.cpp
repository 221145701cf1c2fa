#include "pipeline/frame_check.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <memory>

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
                       const std::vector<std::string>& channels, const FrameDigest* expected) {
  FrameCheck out;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    out.problem = "missing";
    return out;
  }
  std::unique_ptr<Imf::MultiPartInputFile> file;
  try {
    file = std::make_unique<Imf::MultiPartInputFile>(path.c_str());
  } catch (const std::exception& e) {
    out.problem = std::string("unreadable: ") + e.what();
    return out;
  }
  Fnv1a h;  // over every channel's float bits, interleaved, part after part
  std::vector<std::string> names;
  try {
    for (int part = 0; part < file->parts(); ++part) {
      const Imf::Header& header = file->header(part);
      const Imath::Box2i window = header.dataWindow();
      if (part == 0) {
        if (const auto* a =
                header.findTypedAttribute<Imf::StringAttribute>(kFrameDigestPartsAttribute))
          out.digest_parts = a->value();
        if (const auto* a =
                header.findTypedAttribute<Imf::IntAttribute>("liondance:samplesPerPixel"))
          out.samples_per_pixel = a->value();
      }
      const int w = window.max.x - window.min.x + 1, hgt = window.max.y - window.min.y + 1;
      if (part == 0 && (w != width || hgt != height)) {
        out.problem = std::to_string(w) + "x" + std::to_string(hgt) + ", expected " +
                      std::to_string(width) + "x" + std::to_string(height);
        return out;
      }
      std::vector<std::string> part_names;
      for (auto c = header.channels().begin(); c != header.channels().end(); ++c)
        part_names.push_back(c.name());
      const std::size_t nc = part_names.size(), xs = nc * sizeof(float), ys = xs * std::size_t(w);
      std::vector<float> pixels(std::size_t(w) * std::size_t(hgt) * nc);
      Imf::FrameBuffer buffer;
      // OpenEXR addresses a slice by the pixel (0, 0): offset back from the window's corner.
      char* origin = reinterpret_cast<char*>(pixels.data()) -
                     std::ptrdiff_t(window.min.x) * std::ptrdiff_t(xs) -
                     std::ptrdiff_t(window.min.y) * std::ptrdiff_t(ys);
      for (std::size_t c = 0; c < nc; ++c)
        buffer.insert(part_names[c], Imf::Slice(Imf::FLOAT, origin + c * sizeof(float), xs, ys));
      Imf::InputPart in(*file, part);
      in.setFrameBuffer(buffer);
      in.readPixels(window.min.y, window.max.y);
      h.add(pixels.data(), pixels.size() * sizeof(float));
      names.insert(names.end(), part_names.begin(), part_names.end());
    }
  } catch (const std::exception& e) {
    out.problem = std::string("truncated or corrupt: ") + e.what();
    return out;
  }
  for (const std::string& c : channels)
    if (std::find(names.begin(), names.end(), c) == names.end()) {
      out.problem = "channel " + c + " missing";
      return out;
    }
  out.pixel_hash = h.value();
  if (expected) {
    const std::string why = stale_reason(*expected, out.digest_parts);
    if (!why.empty()) {
      out.stale = true;
      out.problem = "stale: " + why;
      return out;
    }
  }
  out.ok = true;
  return out;
}

}  // namespace liondance::pipeline
