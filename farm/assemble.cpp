#include "farm/assemble.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

#include "core/atomic_file.h"
#include "farm/status.h"
#include "pipeline/frame_check.h"
#include "pipeline/frame_list.h"
#include "pipeline/production.h"
#include "pipeline/review.h"
#include "render/colour.h"

namespace liondance::farm {

namespace fs = std::filesystem;
using nlohmann::json;

std::string hash_hex(std::uint64_t h) {
  return fmt::format("{:016x}", h);
}

std::map<int, RenderRecord> read_render_logs(const std::vector<fs::path>& logs,
                                             const std::map<int, std::string>& file_names) {
  std::map<int, RenderRecord> out;
  for (const fs::path& log : logs) {
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      try {
        const json j = json::parse(line);
        if (j.value("status", "") != "rendered") continue;
        const int frame = j.at("frame").get<int>();
        const auto name = file_names.find(frame);
        if (name == file_names.end() ||
            fs::path(j.at("file").get<std::string>()).filename().string() != name->second)
          continue;
        RenderRecord r;
        r.seconds = j.value("seconds", 0.0);
        r.host = j.value("host", "");
        r.spp = j.value("spp", 0);
        out[frame] = r;
      } catch (const json::exception&) {
        // A line cut short by a killed task: skip it.
      }
    }
  }
  return out;
}

std::string manifest_json(const Manifest& m) {
  json frames = json::array();
  for (const ManifestFrame& f : m.frame_list) {
    json j{{"frame", f.frame}, {"file", f.file}, {"ok", f.ok}};
    if (f.ok)
      j["pixel_hash"] = hash_hex(f.pixel_hash);
    else
      j["problem"] = f.problem;
    if (f.render) {
      j["seconds"] = f.render->seconds;
      j["host"] = f.render->host;
      j["spp"] = f.render->spp;
    } else {
      j["seconds"] = nullptr;
      j["host"] = nullptr;
    }
    frames.push_back(j);
  }
  const json j{{"shot", m.shot},
               {"frame_list", m.frames},
               {"width", m.width},
               {"height", m.height},
               {"channels", m.channels},
               {"complete", m.complete},
               {"movie", m.movie},
               {"contact_sheet", m.contact_sheet},
               {"movie_problem", m.movie_problem},
               {"assembled_at", m.assembled_at},
               {"frames", frames}};
  return j.dump(2) + "\n";
}

Manifest read_manifest(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw FarmError(file.string() + ": no manifest");
  Manifest m;
  try {
    const json j = json::parse(in);
    m.shot = j.at("shot").get<std::string>();
    m.frames = j.at("frame_list").get<std::string>();
    m.width = j.at("width").get<int>();
    m.height = j.at("height").get<int>();
    m.channels = j.at("channels").get<std::vector<std::string>>();
    m.complete = j.at("complete").get<bool>();
    m.movie = j.value("movie", "");
    m.contact_sheet = j.value("contact_sheet", "");
    m.movie_problem = j.value("movie_problem", "");
    m.assembled_at = j.value("assembled_at", 0.0);
    for (const json& f : j.at("frames")) {
      ManifestFrame mf;
      mf.frame = f.at("frame").get<int>();
      mf.file = f.at("file").get<std::string>();
      mf.ok = f.at("ok").get<bool>();
      mf.problem = f.value("problem", "");
      if (mf.ok) mf.pixel_hash = std::stoull(f.at("pixel_hash").get<std::string>(), nullptr, 16);
      if (f.contains("seconds") && f["seconds"].is_number()) {
        RenderRecord r;
        r.seconds = f["seconds"].get<double>();
        r.host = f["host"].is_string() ? f["host"].get<std::string>() : "";
        r.spp = f.value("spp", 0);
        mf.render = r;
      }
      m.frame_list.push_back(mf);
    }
  } catch (const std::exception& e) {
    throw FarmError(file.string() + ": " + e.what());
  }
  return m;
}

fs::path manifest_path(const FarmState& state) {
  return pipeline::output_folder(state.pattern, state.shot) /
         (pipeline::shot_name(state.shot) + ".manifest.json");
}

std::vector<fs::path> render_logs(const FarmState& state) {
  std::vector<fs::path> out;
  const fs::path plain = pipeline::render_log_file(state.pattern, state.shot);
  if (fs::exists(plain)) out.push_back(plain);
  std::vector<std::pair<fs::file_time_type, fs::path>> tasks;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(state.logs(), ec)) {
    const std::string name = e.path().filename().string();
    const std::string suffix = ".render.jsonl";
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      tasks.emplace_back(fs::last_write_time(e.path(), ec), e.path());
  }
  std::sort(tasks.begin(), tasks.end());
  for (const auto& t : tasks)
    out.push_back(t.second);
  return out;
}

Manifest assemble(const FarmState& state, std::ostream& out) {
  shot::Shot shot;
  try {
    shot = shot::load_shot(state.shot);
  } catch (const shot::ShotError& e) {
    throw FarmError(e.what());
  }
  std::vector<int> frames;
  try {
    frames = pipeline::parse_frame_list(state.frames);
  } catch (const pipeline::FrameListError& e) {
    throw FarmError(state.file().string() + ": frames: " + e.what());
  }

  // Check every frame.
  Manifest m;
  m.shot = state.shot;
  m.frames = state.frames;
  m.width = shot.render.width;
  m.height = shot.render.height;
  m.channels = pipeline::expected_channels(shot.render);
  std::map<int, std::string> names;
  for (int f : frames)
    names[f] = pipeline::frame_file(state.pattern, state.shot, f).filename().string();
  const std::map<int, RenderRecord> records = read_render_logs(render_logs(state), names);
  const pipeline::ShotDigest digest = farm_digest(state, shot);
  int bad = 0;
  for (int f : frames) {
    ManifestFrame mf;
    mf.frame = f;
    mf.file = pipeline::frame_file(state.pattern, state.shot, f).string();
    const pipeline::FrameDigest expected = digest.frame(f);
    const pipeline::FrameCheck c =
        pipeline::check_frame(mf.file, m.width, m.height, m.channels, &expected);
    mf.ok = c.ok;
    mf.problem = c.problem;
    mf.pixel_hash = c.pixel_hash;
    if (auto r = records.find(f); r != records.end()) mf.render = r->second;
    if (!c.ok) {
      ++bad;
      out << fmt::format("frame {}: {}: {}\n", f, mf.file, c.problem);
    }
    m.frame_list.push_back(mf);
  }
  m.complete = bad == 0;

  // Previews, movie and contact sheet, from frames that are all there.
  const fs::path dir = pipeline::output_folder(state.pattern, state.shot);
  const std::string name = pipeline::shot_name(state.shot);
  if (m.complete) {
    const std::string config =
        shot.output.colour_config.empty() ? "" : shot.resolve(shot.output.colour_config).string();
    const render::ColourConfig colour = render::ColourConfig::load(config);
    const render::PreviewView view{shot.output.display, shot.output.view};
    std::vector<fs::path> previews;
    for (const ManifestFrame& mf : m.frame_list) {
      const fs::path png = pipeline::preview_path(mf.file);
      fs::create_directories(png.parent_path());
      pipeline::preview_from_frame(mf.file, png, colour, view);
      previews.push_back(png);
    }
    // Every k-th frame plays at fps / k, so the movie runs in real time (as render does).
    int step = frames.size() > 1 ? frames[1] - frames[0] : 1;
    for (std::size_t i = 1; i < frames.size(); ++i)
      if (frames[i] - frames[i - 1] != step) step = 1;
    const double rate = shot.animation.fps / std::max(step, 1);
    const fs::path movie = dir / (name + ".mp4");
    const fs::path sheet = dir / (name + ".contact.png");
    m.movie_problem = pipeline::write_preview_movie(previews, rate, movie);
    if (m.movie_problem.empty())
      m.movie = movie.string();
    else
      out << "warning: no preview movie: " << m.movie_problem << "\n";
    pipeline::write_review_sheet(previews, frames, sheet);
    m.contact_sheet = sheet.string();
  }
  m.assembled_at = unix_now();
  write_file_atomically(manifest_path(state), manifest_json(m));
  if (m.complete)
    out << fmt::format("{}: {} frames verified; manifest {}, movie {}, contact sheet {}\n", name,
                       frames.size(), manifest_path(state).string(),
                       m.movie.empty() ? "(none)" : m.movie, m.contact_sheet);
  else
    out << fmt::format("{}: {} of {} frames missing or invalid; manifest {}\n", name, bad,
                       frames.size(), manifest_path(state).string());
  return m;
}

}  // namespace liondance::farm
