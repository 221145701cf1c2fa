#pragma once
// The step after every render task: check each frame of the farm (a complete EXR of the
// expected size and channels, rendered with the shot and binary the farm has now), write a preview
// per frame, the preview movie and the contact sheet, and a manifest: per frame its file, the hash
// of its pixels, the seconds it took and the host that rendered it (from the tasks' render logs).

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "farm/farm_state.h"

namespace liondance::farm {

// What a render log line says about one frame it rendered.
struct RenderRecord {
  double seconds = 0;
  std::string host;  // "" in logs written before the host was logged
  int spp = 0;
};

// Frame -> the latest "rendered" line for that frame among `logs` (later files in the list
// override earlier ones, later lines earlier lines). A line counts only when its file's name
// is the frame's expected file name (`file_names`); lines that do not parse are skipped.
std::map<int, RenderRecord> read_render_logs(
    const std::vector<std::filesystem::path>& logs,
    const std::map<int, std::string>& file_names);  // frame -> expected file name

struct ManifestFrame {
  int frame = 0;
  std::string file;
  bool ok = false;
  std::string problem;  // when not ok
  std::uint64_t pixel_hash = 0;
  std::optional<RenderRecord> render;  // none when no log line names it
};

struct Manifest {
  std::string shot;
  std::string frames;  // the frame list
  int width = 0, height = 0;
  std::vector<std::string> channels;
  bool complete = false;  // every frame ok
  std::string movie, contact_sheet, movie_problem;
  double assembled_at = 0;
  std::vector<ManifestFrame> frame_list;
};

std::string manifest_json(const Manifest& m);
// Throws FarmError when the file is missing or malformed.
Manifest read_manifest(const std::filesystem::path& file);

// "00ff..." (16 hex digits): pixel hashes in JSON as strings (exact, unlike a JSON number).
std::string hash_hex(std::uint64_t h);

// <output folder>/<shot>.manifest.json.
std::filesystem::path manifest_path(const FarmState& state);

// The render logs of the farm, oldest first: the shot's default log (an earlier plain render),
// then the tasks' logs by modification time.
std::vector<std::filesystem::path> render_logs(const FarmState& state);

// Checks every frame and writes the manifest; when every frame is ok also the previews, the
// movie and the contact sheet. Progress and problems go to `out`. Throws FarmError when the
// shot cannot be read.
Manifest assemble(const FarmState& state, std::ostream& out);

}  // namespace liondance::farm
