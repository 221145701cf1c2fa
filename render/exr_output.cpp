#include "render/exr_output.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "render/limits.h"
#include "render/output_file.h"

#ifndef LIONDANCE_VERSION
#define LIONDANCE_VERSION "unknown"
#endif

namespace liondance::render {

namespace {

using Vec3 = std::array<float, 3>;

float dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Matrix44 multiply(const Matrix44& a, const Matrix44& b) {
  Matrix44 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        r[i][j] += a[i][k] * b[k][j];
  return r;
}

Imath::M44f to_imath(const Matrix44& m) {
  Imath::M44f r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r[i][j] = m[i][j];
  return r;
}

Matrix44 from_imath(const Imath::M44f& m) {
  Matrix44 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r[i][j] = m[i][j];
  return r;
}

Imf::Compression to_imf(Compression c) {
  switch (c) {
    case Compression::kNone:
      return Imf::NO_COMPRESSION;
    case Compression::kZip:
      return Imf::ZIP_COMPRESSION;
    case Compression::kPiz:
      return Imf::PIZ_COMPRESSION;
    case Compression::kDwaa:
      return Imf::DWAA_COMPRESSION;
  }
  return Imf::ZIP_COMPRESSION;
}

Compression from_imf(Imf::Compression c) {
  switch (c) {
    case Imf::ZIP_COMPRESSION:
      return Compression::kZip;
    case Imf::PIZ_COMPRESSION:
      return Compression::kPiz;
    case Imf::DWAA_COMPRESSION:
      return Compression::kDwaa;
    default:
      return Compression::kNone;
  }
}

std::string channel_name(const ImageLayer& layer, const std::string& channel) {
  if (layer.name.empty()) return channel;
  if (layer.channels.size() == 1 && channel == layer.name) return channel;
  return layer.name + "." + channel;
}

// The attributes every part carries (multi-part files must repeat the shared ones).
void add_metadata(Imf::Header& header, const ExrMetadata& m) {
  const Chromaticities& c = m.chromaticities;
  Imf::addChromaticities(
      header,
      Imf::Chromaticities(Imath::V2f(c.red[0], c.red[1]), Imath::V2f(c.green[0], c.green[1]),
                          Imath::V2f(c.blue[0], c.blue[1]), Imath::V2f(c.white[0], c.white[1])));
  if (!m.colour_space.empty()) {
    header.insert("oiio:ColorSpace", Imf::StringAttribute(m.colour_space));
    header.insert("colorSpace", Imf::StringAttribute(m.colour_space));
  }
  if (m.camera) {
    Imf::addWorldToCamera(header, to_imath(m.camera->world_to_camera));
    Imf::addWorldToNDC(header, to_imath(m.camera->world_to_ndc));
  }
  if (m.samples_per_pixel > 0)
    header.insert("liondance:samplesPerPixel", Imf::IntAttribute(m.samples_per_pixel));
  if (m.render_seconds >= 0)
    header.insert("liondance:renderSeconds", Imf::FloatAttribute(float(m.render_seconds)));
  if (m.frame) header.insert("liondance:frame", Imf::IntAttribute(*m.frame));
  header.insert("software", Imf::StringAttribute(m.software.empty()
                                                     ? std::string("liondance ") + LIONDANCE_VERSION
                                                     : m.software));
  for (const auto& [key, value] : m.strings)
    header.insert(key, Imf::StringAttribute(value));
}

// One part's layers with their frame buffer; half layers are converted into `halves` first
// (Imf does not convert on write: a FLOAT slice into a HALF channel throws).
struct Part {
  Imf::Header header;
  std::vector<const ImageLayer*> layers;
  std::vector<std::vector<Imath::half>> halves;
  Imf::FrameBuffer frame_buffer;
  std::uint64_t clamped = 0;  // half values beyond +-kMaxHalf written as +-kMaxHalf

  void build(int width, int height) {
    std::size_t pixels = std::size_t(width) * std::size_t(height);
    halves.reserve(layers.size());
    for (const ImageLayer* layer : layers) {
      std::size_t n = layer->channels.size();
      const bool half = layer->type == PixelType::kHalf;
      char* base = nullptr;
      std::size_t element = sizeof(float);
      if (half) {
        std::vector<Imath::half>& h = halves.emplace_back(pixels * n);
        for (std::size_t i = 0; i < h.size(); ++i) {
          float v = layer->data[i];
          if (std::abs(v) > kMaxHalf) {  // Inf included; beyond it a half rounds to Inf
            v = std::copysign(kMaxHalf, v);
            ++clamped;
          }
          h[i] = Imath::half(v);
        }
        base = reinterpret_cast<char*>(h.data());
        element = sizeof(Imath::half);
      } else {
        base = const_cast<char*>(reinterpret_cast<const char*>(layer->data));
      }
      Imf::PixelType type = half ? Imf::HALF : Imf::FLOAT;
      for (std::size_t c = 0; c < n; ++c) {
        std::string name = channel_name(*layer, layer->channels[c]);
        header.channels().insert(name, Imf::Channel(type));
        frame_buffer.insert(name, Imf::Slice(type, base + c * element, n * element,
                                             n * element * std::size_t(width)));
      }
    }
  }
};

}  // namespace

std::optional<Compression> parse_compression(const std::string& name) {
  if (name == "none") return Compression::kNone;
  if (name == "zip") return Compression::kZip;
  if (name == "piz") return Compression::kPiz;
  if (name == "dwaa") return Compression::kDwaa;
  return std::nullopt;
}

const char* compression_name(Compression c) {
  switch (c) {
    case Compression::kNone:
      return "none";
    case Compression::kZip:
      return "zip";
    case Compression::kPiz:
      return "piz";
    case Compression::kDwaa:
      return "dwaa";
  }
  return "zip";
}

ExrCamera exr_camera(const std::array<float, 3>& eye, const std::array<float, 3>& right,
                     const std::array<float, 3>& up, const std::array<float, 3>& forward,
                     float vertical_fov_radians, float aspect, float near_clip, float far_clip) {
  ExrCamera camera;
  // World to camera: the inverse of the rigid camera-to-world whose rows are right, up, forward
  // and eye (row vectors), i.e. the axes as columns and -eye projected on them.
  Matrix44& w2c = camera.world_to_camera;
  for (int i = 0; i < 3; ++i) {
    w2c[i] = {right[i], up[i], forward[i], 0.0f};
  }
  w2c[3] = {-dot(eye, right), -dot(eye, up), -dot(eye, forward), 1.0f};

  // Camera to NDC: x / (z tan_x) in [-1, 1] -> [0, 1], y flipped so that row 0 is the top;
  // w = z; z / w runs 0..1 from the near to the far clip.
  float tan_y = std::tan(vertical_fov_radians / 2), tan_x = tan_y * aspect;
  float f = far_clip, n = near_clip;
  Matrix44 projection{};
  projection[0][0] = 0.5f / tan_x;
  projection[1][1] = -0.5f / tan_y;
  projection[2] = {0.5f, 0.5f, f / (f - n), 1.0f};
  projection[3][2] = -f * n / (f - n);
  camera.world_to_ndc = multiply(w2c, projection);
  return camera;
}

std::uint64_t write_exr(const std::filesystem::path& path, int width, int height,
                        std::span<const ImageLayer> layers, const ExrMetadata& metadata,
                        Compression compression) {
  // Check the layers before touching the file system
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("EXR " + path.string() + ": empty image");
  if (layers.empty()) throw std::invalid_argument("EXR " + path.string() + ": no layers");
  std::set<std::string> names;
  bool any_colour = false, any_data = false;
  for (const ImageLayer& layer : layers) {
    if (layer.channels.empty() || !layer.data)
      throw std::invalid_argument("EXR layer '" + layer.name + "' has no channels or no pixels");
    for (const std::string& channel : layer.channels)
      if (!names.insert(channel_name(layer, channel)).second)
        throw std::invalid_argument("EXR channel '" + channel_name(layer, channel) +
                                    "' appears twice");
    (layer.colour ? any_colour : any_data) = true;
  }

  // Parts: one, or colour (DWAA) + data (ZIP) so that lossy compression never touches data
  const bool lossy = compression == Compression::kDwaa;
  const bool split = lossy && any_colour && any_data;
  std::vector<Part> parts(split ? 2 : 1);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    Compression c = compression;
    if (lossy && (split ? p == 1 : !any_colour)) c = Compression::kZip;
    parts[p].header =
        Imf::Header(width, height, 1.0f, Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y, to_imf(c));
    add_metadata(parts[p].header, metadata);
    if (split) {
      parts[p].header.setName(p == 0 ? "colour" : "data");
      parts[p].header.setType(Imf::SCANLINEIMAGE);
    }
  }
  for (const ImageLayer& layer : layers)
    parts[split && !layer.colour ? 1 : 0].layers.push_back(&layer);
  for (Part& part : parts)
    part.build(width, height);

  // Write a temporary beside the target, then rename it over the target
  TemporaryOutput out(path);
  try {
    if (parts.size() == 1) {
      Imf::OutputFile file(out.path().c_str(), parts[0].header, Imf::globalThreadCount());
      file.setFrameBuffer(parts[0].frame_buffer);
      file.writePixels(height);
    } else {
      std::vector<Imf::Header> headers;
      for (const Part& part : parts)
        headers.push_back(part.header);
      Imf::MultiPartOutputFile file(out.path().c_str(), headers.data(), int(headers.size()), false,
                                    Imf::globalThreadCount());
      for (std::size_t p = 0; p < parts.size(); ++p) {
        Imf::OutputPart part(file, int(p));
        part.setFrameBuffer(parts[p].frame_buffer);
        part.writePixels(height);
      }
    }
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write EXR " + path.string() + ": " + e.what());
  }
  out.commit();
  std::uint64_t clamped = 0;
  for (const Part& part : parts)
    clamped += part.clamped;
  return clamped;
}

const ExrChannel* ExrImage::channel(const std::string& name) const {
  for (const ExrChannel& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

std::string ExrImage::string_attribute(const std::string& name) const {
  for (const auto& [key, value] : strings)
    if (key == name) return value;
  return {};
}

std::optional<double> ExrImage::number_attribute(const std::string& name) const {
  for (const auto& [key, value] : numbers)
    if (key == name) return value;
  return std::nullopt;
}

ExrImage read_exr(const std::filesystem::path& path) {
  ExrImage image;
  try {
    Imf::MultiPartInputFile file(path.c_str(), Imf::globalThreadCount());
    for (int p = 0; p < file.parts(); ++p) {
      const Imf::Header& header = file.header(p);
      const Imath::Box2i window = header.dataWindow();
      int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
      if (p == 0) {
        image.width = width;
        image.height = height;
        if (Imf::hasChromaticities(header)) {
          const Imf::Chromaticities& c = Imf::chromaticities(header);
          image.chromaticities = Chromaticities{{c.red.x, c.red.y},
                                                {c.green.x, c.green.y},
                                                {c.blue.x, c.blue.y},
                                                {c.white.x, c.white.y}};
        }
        if (Imf::hasWorldToCamera(header) && Imf::hasWorldToNDC(header))
          image.camera = ExrCamera{from_imath(Imf::worldToCamera(header)),
                                   from_imath(Imf::worldToNDC(header))};
        for (auto it = header.begin(); it != header.end(); ++it) {
          const Imf::Attribute& a = it.attribute();
          if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&a))
            image.strings.emplace_back(it.name(), s->value());
          else if (auto* i = dynamic_cast<const Imf::IntAttribute*>(&a))
            image.numbers.emplace_back(it.name(), i->value());
          else if (auto* f = dynamic_cast<const Imf::FloatAttribute*>(&a))
            image.numbers.emplace_back(it.name(), f->value());
          else if (auto* d = dynamic_cast<const Imf::DoubleAttribute*>(&a))
            image.numbers.emplace_back(it.name(), d->value());
        }
      }
      image.part_compression.push_back(from_imf(header.compression()));

      Imf::FrameBuffer frame_buffer;
      std::size_t first = image.channels.size();
      for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
        ExrChannel& c = image.channels.emplace_back();
        c.name = it.name();
        c.type = it.channel().type == Imf::HALF ? PixelType::kHalf : PixelType::kFloat;
        c.part = p;
        c.pixels.resize(std::size_t(width) * std::size_t(height));
      }
      for (std::size_t i = first; i < image.channels.size(); ++i) {
        ExrChannel& c = image.channels[i];
        frame_buffer.insert(c.name, Imf::Slice::Make(Imf::FLOAT, c.pixels.data(), window,
                                                     sizeof(float), sizeof(float) * width));
      }
      Imf::InputPart part(file, p);
      part.setFrameBuffer(frame_buffer);
      part.readPixels(window.min.y, window.max.y);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read EXR " + path.string() + ": " + e.what());
  }
  return image;
}

}  // namespace liondance::render
