#include "pipeline/review.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/image_io.h"
#include "core/process.h"

namespace liondance::pipeline {

void preview_from_frame(const std::filesystem::path& exr, const std::filesystem::path& png,
                        const render::ColourConfig& colour, const render::PreviewView& view) {
  image_io::Codec& codec = image_io::codec();  // a PluginError says where it looked
  image_io::Raster frame;
  try {
    frame = codec.read(exr, 4);  // R, G, B, A come first
  } catch (const std::exception& e) {
    throw std::runtime_error(exr.string() + ": " + e.what());
  }
  if (frame.channel_count() != 4)
    throw std::runtime_error(exr.string() + ": RGBA expected, " +
                             std::to_string(frame.channel_count()) + " channels found");
  std::filesystem::create_directories(png.parent_path());
  render::write_preview(png, frame.width, frame.height, 4, frame.pixels.data(), colour,
                        colour.working_space(), view);
}

std::filesystem::path preview_path(const std::filesystem::path& frame) {
  std::filesystem::path p = frame.parent_path() / "preview" / frame.filename();
  p.replace_extension(".png");
  return p;
}

std::string write_preview_movie(const std::vector<std::filesystem::path>& previews, double fps,
                                const std::filesystem::path& movie) {
  if (previews.empty()) return "no frames";
  // ffmpeg wants a numbered sequence: link the previews as 000000.png, 000001.png, ...
  const std::filesystem::path work = movie.parent_path() / (".movie-" + movie.filename().string());
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
  std::filesystem::create_directories(work);
  for (std::size_t i = 0; i < previews.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.png", i);
    std::filesystem::create_symlink(std::filesystem::absolute(previews[i]), work / name);
  }
  const std::filesystem::path tmp = work / ("out" + movie.extension().string());
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const Captured ffmpeg =
      run_capture({"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", rate, "-i",
                   (work / "%06d.png").string(), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v",
                   "libx264", "-pix_fmt", "yuv420p", "-crf", "18", tmp.string()});
  std::string problem;
  if (ffmpeg.status == 127) {
    problem = "ffmpeg not found (install Debian's ffmpeg)";
  } else if (ffmpeg.status != 0) {
    std::istringstream err(ffmpeg.err);
    std::string line, last;
    while (std::getline(err, line))
      if (!line.empty()) last = line;
    problem = "ffmpeg exited with " + std::to_string(ffmpeg.status) + ": " + last;
  } else {
    std::filesystem::rename(tmp, movie, ec);
    if (ec) problem = "cannot rename the movie to " + movie.string() + ": " + ec.message();
  }
  std::filesystem::remove_all(work, ec);
  return problem;
}

void write_review_sheet(const std::vector<std::filesystem::path>& previews,
                        const std::vector<int>& frames, const std::filesystem::path& sheet,
                        int max_cells) {
  if (previews.empty()) throw std::runtime_error(sheet.string() + ": no frames for the sheet");
  const int n = std::min<int>(max_cells, int(previews.size()));
  std::vector<std::size_t> pick;
  for (int i = 0; i < n; ++i)
    pick.push_back(n == 1 ? 0
                          : std::size_t(std::lround(double(i) * (previews.size() - 1) / (n - 1))));
  constexpr int kColumns = 4, kCellWidth = 320, kGap = 6, kLabel = 22;
  image_io::Codec& codec = image_io::codec();
  auto read = [&](const std::filesystem::path& p) {
    try {
      return codec.read(p, 3);
    } catch (const std::exception& e) {
      throw std::runtime_error(p.string() + ": " + e.what());
    }
  };
  const image_io::Raster first = read(previews[pick[0]]);
  const int cell_h = std::max(1, int(std::lround(double(kCellWidth) * first.height / first.width)));
  const int cols = std::min(kColumns, n), rows = (n + kColumns - 1) / kColumns;
  image_io::Raster out;
  out.width = cols * (kCellWidth + kGap) + kGap;
  out.height = rows * (cell_h + kLabel + kGap) + kGap;
  out.channels = {"R", "G", "B"};
  out.pixels.assign(std::size_t(out.width) * std::size_t(out.height) * 3, 0.08f);  // background
  for (int i = 0; i < n; ++i) {
    image_io::Raster img = read(previews[pick[i]]);
    if (img.channel_count() != 3)
      throw std::runtime_error(previews[pick[i]].string() + ": not RGB");
    const image_io::Raster small = codec.resize(img, kCellWidth, cell_h);
    const int x = kGap + (i % kColumns) * (kCellWidth + kGap);
    const int y = kGap + (i / kColumns) * (cell_h + kLabel + kGap);
    for (int row = 0; row < cell_h; ++row)
      std::copy_n(small.pixels.begin() + std::ptrdiff_t(row) * kCellWidth * 3, kCellWidth * 3,
                  out.pixels.begin() + (std::ptrdiff_t(y + kLabel + row) * out.width + x) * 3);
    const float white[3] = {0.9f, 0.9f, 0.9f};
    // Labels need a font; without one the sheet is still written.
    codec.draw_text(out, x + 2, y + kLabel - 5, "frame " + std::to_string(frames[pick[i]]), 16,
                    "DejaVuSans", white);
  }
  image_io::write_file(sheet, out, image_io::Depth::kUInt8);
}

}  // namespace liondance::pipeline
