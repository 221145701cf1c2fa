#include "cli/contact_sheet.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/image_io.h"

namespace liondance::cli {

namespace {

struct Bounds {
  double lo[3] = {1e30, 1e30, 1e30};
  double hi[3] = {-1e30, -1e30, -1e30};
};

// One orthographic view: screen x, screen y (up) and depth (smaller is nearer) as axes.
struct View {
  int sx, sy, depth;  // world axis indices
  double depth_sign;  // +1: smaller world coordinate is nearer
  int x0, y0, w, h;   // pixel rectangle
  double scale;       // pixels per metre
  double cx, cy;      // world coordinates at the rectangle's centre
};

class Raster {
 public:
  Raster(int w, int h) : w_(w), h_(h), rgb_(std::size_t(w) * h * 3, 1.0f), z_(std::size_t(w) * h) {
    clear_depth();
  }
  void clear_depth() { std::fill(z_.begin(), z_.end(), std::numeric_limits<float>::infinity()); }
  void fill(int x0, int y0, int w, int h, std::array<float, 3> c) {
    for (int y = std::max(0, y0); y < std::min(h_, y0 + h); ++y)
      for (int x = std::max(0, x0); x < std::min(w_, x0 + w); ++x)
        for (int k = 0; k < 3; ++k)
          rgb_[(std::size_t(y) * w_ + x) * 3 + k] = c[k];
  }

  void draw(const View& v, const SheetMesh& mesh) {
    const std::vector<float>& p = mesh.positions;
    // Light from the viewer's upper left, a little towards them.
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      double sx[3], sy[3], sz[3], world[3][3];
      for (int k = 0; k < 3; ++k) {
        const float* q = &p[3 * mesh.indices[t + k]];
        for (int a = 0; a < 3; ++a)
          world[k][a] = q[a];
        sx[k] = v.x0 + 0.5 * v.w + (q[v.sx] - v.cx) * v.scale;
        sy[k] = v.y0 + 0.5 * v.h - (q[v.sy] - v.cy) * v.scale;
        sz[k] = v.depth_sign * q[v.depth];
      }
      // Face normal, in view axes, for shading (two-sided).
      double e1[3], e2[3];
      for (int a = 0; a < 3; ++a)
        e1[a] = world[1][a] - world[0][a], e2[a] = world[2][a] - world[0][a];
      double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                     e1[0] * e2[1] - e1[1] * e2[0]};
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len == 0) continue;
      const double nx = n[v.sx] / len, ny = n[v.sy] / len, nz = -v.depth_sign * n[v.depth] / len;
      const double l[3] = {-0.45, 0.6, 0.66};  // screen right, up, towards the viewer
      double lambert = std::fabs(nx * l[0] + ny * l[1] + nz * l[2]);
      const float shade = float(0.3 + 0.7 * lambert);
      const std::array<float, 3> c = {mesh.colour[0] * shade, mesh.colour[1] * shade,
                                      mesh.colour[2] * shade};
      // Edge functions over the bounding box, clipped to the view rectangle.
      const int xa = std::max(v.x0, int(std::floor(std::min({sx[0], sx[1], sx[2]}))));
      const int xb = std::min(v.x0 + v.w - 1, int(std::ceil(std::max({sx[0], sx[1], sx[2]}))));
      const int ya = std::max(v.y0, int(std::floor(std::min({sy[0], sy[1], sy[2]}))));
      const int yb = std::min(v.y0 + v.h - 1, int(std::ceil(std::max({sy[0], sy[1], sy[2]}))));
      const double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
      if (std::fabs(area) < 1e-12) continue;
      for (int y = ya; y <= yb; ++y)
        for (int x = xa; x <= xb; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          double b0 = ((sx[1] - px) * (sy[2] - py) - (sx[2] - px) * (sy[1] - py)) / area;
          double b1 = ((sx[2] - px) * (sy[0] - py) - (sx[0] - px) * (sy[2] - py)) / area;
          double b2 = 1.0 - b0 - b1;
          if (b0 < 0 || b1 < 0 || b2 < 0) continue;
          const float z = float(b0 * sz[0] + b1 * sz[1] + b2 * sz[2]);
          const std::size_t i = std::size_t(y) * w_ + x;
          if (z >= z_[i]) continue;
          z_[i] = z;
          for (int k = 0; k < 3; ++k)
            rgb_[i * 3 + k] = c[k];
        }
    }
  }

  const std::vector<float>& rgb() const { return rgb_; }

 private:
  int w_, h_;
  std::vector<float> rgb_;
  std::vector<float> z_;
};

}  // namespace

void write_contact_sheet(const std::filesystem::path& path, const std::vector<SheetFrame>& frames,
                         const SheetOptions& options) {
  if (frames.empty()) throw std::runtime_error(path.string() + ": no frames to draw");
  // One scale for all frames: the union of every frame's bounds.
  Bounds b;
  for (const SheetFrame& f : frames)
    for (const SheetMesh& m : f.meshes)
      for (std::size_t i = 0; i + 2 < m.positions.size(); i += 3)
        for (int a = 0; a < 3; ++a) {
          b.lo[a] = std::min(b.lo[a], double(m.positions[i + a]));
          b.hi[a] = std::max(b.hi[a], double(m.positions[i + a]));
        }
  for (int a = 0; a < 3; ++a)
    b.lo[a] -= options.margin, b.hi[a] += options.margin;
  b.lo[2] = std::max(b.lo[2], -0.1);
  const double ex = b.hi[0] - b.lo[0], ey = b.hi[1] - b.lo[1], ez = b.hi[2] - b.lo[2];
  const int cw = options.cell_width;
  const double scale = cw / ex;
  const int side_h = int(std::ceil(ez * scale)), top_h = int(std::ceil(ey * scale));
  const int label_h = 28, title_h = options.title.empty() ? 0 : 36, gap = 6;
  const int width = int(frames.size()) * (cw + gap) + gap;
  const int height = title_h + label_h + side_h + gap + top_h + gap;
  Raster r(width, height);
  r.fill(0, 0, width, height, {0.12f, 0.12f, 0.14f});
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const int x0 = gap + int(f) * (cw + gap);
    View side{0,
              2,
              1,
              1.0,
              x0,
              title_h + label_h,
              cw,
              side_h,
              scale,
              0.5 * (b.lo[0] + b.hi[0]),
              0.5 * (b.lo[2] + b.hi[2])};
    View top{0,
             1,
             2,
             -1.0,
             x0,
             title_h + label_h + side_h + gap,
             cw,
             top_h,
             scale,
             0.5 * (b.lo[0] + b.hi[0]),
             0.5 * (b.lo[1] + b.hi[1])};
    r.fill(side.x0, side.y0, side.w, side.h, {0.80f, 0.84f, 0.90f});
    r.fill(top.x0, top.y0, top.w, top.h, {0.72f, 0.74f, 0.70f});
    // Ground line in the side view.
    const int ground = int(side.y0 + 0.5 * side.h - (0.0 - side.cy) * scale);
    r.fill(side.x0, ground, side.w, std::max(0, side.y0 + side.h - ground), {0.55f, 0.52f, 0.48f});
    for (const View& v : {side, top}) {
      r.clear_depth();
      for (const SheetMesh& m : frames[f].meshes)
        r.draw(v, m);
    }
  }

  image_io::Raster image;
  image.width = width;
  image.height = height;
  image.channels = {"R", "G", "B"};
  image.pixels = r.rgb();
  // Labels, when a font is found (without one the sheet just has no labels).
  image_io::Codec& codec = image_io::codec();
  const float white[3] = {0.95f, 0.95f, 0.95f};
  std::string font;
  for (const char* candidate :
       {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"})
    if (std::filesystem::exists(candidate)) font = candidate;
  if (!options.title.empty()) codec.draw_text(image, gap, 26, options.title, 22, font, white);
  for (std::size_t f = 0; f < frames.size(); ++f)
    codec.draw_text(image, gap + int(f) * (cw + gap) + 4, title_h + 20, frames[f].label, 18, font,
                    white);
  image_io::write_file(path, image, image_io::Depth::kUInt8);
}

}  // namespace liondance::cli
