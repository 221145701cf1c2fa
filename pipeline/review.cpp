#include "pipeline/review.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/process.h"

namespace liondance::pipeline {

void preview_from_frame(const std::filesystem::path& exr, const std::filesystem::path& png,
                        const render::ColourConfig& colour, const render::PreviewView& view) {
  OIIO::ImageBuf img(exr.string());
  if (!img.read(0, 0, 0, 4, true, OIIO::TypeDesc::FLOAT))
    throw std::runtime_error(exr.string() + ": " + img.geterror());
  const OIIO::ImageSpec& spec = img.spec();
  std::vector<float> px(std::size_t(spec.width) * spec.height * 4);
  img.get_pixels(OIIO::ROI(0, spec.width, 0, spec.height, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT,
                 px.data());
  std::filesystem::create_directories(png.parent_path());
  render::write_preview(png, spec.width, spec.height, 4, px.data(), colour, colour.working_space(),
                        view);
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
  OIIO::ImageBuf first(previews[pick[0]].string());
  if (!first.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw std::runtime_error(previews[pick[0]].string() + ": " + first.geterror());
  const int cell_h =
      std::max(1, int(std::lround(double(kCellWidth) * first.spec().height / first.spec().width)));
  const int cols = std::min(kColumns, n), rows = (n + kColumns - 1) / kColumns;
  OIIO::ImageSpec spec(cols * (kCellWidth + kGap) + kGap, rows * (cell_h + kLabel + kGap) + kGap, 3,
                       OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf out(spec);
  const float background[3] = {0.08f, 0.08f, 0.08f};
  OIIO::ImageBufAlgo::fill(out, background);
  for (int i = 0; i < n; ++i) {
    OIIO::ImageBuf img(previews[pick[i]].string());
    if (!img.read(0, 0, true, OIIO::TypeDesc::FLOAT))
      throw std::runtime_error(previews[pick[i]].string() + ": " + img.geterror());
    OIIO::ImageBuf small =
        OIIO::ImageBufAlgo::resize(img, "", 0.0f, OIIO::ROI(0, kCellWidth, 0, cell_h, 0, 1, 0, 3));
    const int x = kGap + (i % kColumns) * (kCellWidth + kGap);
    const int y = kGap + (i / kColumns) * (cell_h + kLabel + kGap);
    OIIO::ImageBufAlgo::paste(out, x, y + kLabel, 0, 0, small);
    const float white[3] = {0.9f, 0.9f, 0.9f};
    // Labels need a font; without one the sheet is still written.
    OIIO::ImageBufAlgo::render_text(out, x + 2, y + kLabel - 5,
                                    "frame " + std::to_string(frames[pick[i]]), 16, "DejaVuSans",
                                    white);
  }
  std::filesystem::path tmp = sheet;
  tmp += ".tmp.png";
  if (!out.write(tmp.string(), OIIO::TypeDesc::UINT8))
    throw std::runtime_error(sheet.string() + ": " + out.geterror());
  std::error_code ec;
  std::filesystem::rename(tmp, sheet, ec);
  if (ec) throw std::runtime_error(sheet.string() + ": " + ec.message());
}

}  // namespace liondance::pipeline
