#pragma once
// Review outputs of a rendered range: per-frame previews (display-referred PNGs), a preview
// movie (ffmpeg, H.264) and a contact sheet (a grid of thumbnails with frame numbers).

#include <filesystem>
#include <string>
#include <vector>

#include "render/preview.h"

namespace liondance::pipeline {

// A preview (PNG) of a frame on disk, through `view` of `colour` (what render writes per frame;
// for resumed frames and the farm's assemble step). Throws std::runtime_error naming the file.
void preview_from_frame(const std::filesystem::path& exr, const std::filesystem::path& png,
                        const render::ColourConfig& colour, const render::PreviewView& view);

// Beside the frames: renders/default.0007.exr -> renders/preview/default.0007.png.
std::filesystem::path preview_path(const std::filesystem::path& frame);

// The movie from `previews` (in order) at `fps`, written atomically. Returns "" on success,
// else what went wrong (ffmpeg missing, its exit status and last output line).
std::string write_preview_movie(const std::vector<std::filesystem::path>& previews, double fps,
                                const std::filesystem::path& movie);

// Up to `max_cells` previews spread over the list, 4 columns, each labelled with its frame
// number. Throws std::runtime_error naming the file when an image cannot be read or written.
void write_review_sheet(const std::vector<std::filesystem::path>& previews,
                        const std::vector<int>& frames, const std::filesystem::path& sheet,
                        int max_cells = 12);

}  // namespace liondance::pipeline
