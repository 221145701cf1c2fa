#include "compare/html_report.h"
#include "core/markup.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace liondance::compare {

namespace {

// A relative link: everything but unreserved characters and '/' percent-encoded.
std::string url(std::string_view path) {
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      out += char(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

std::string img(const std::string& path, const char* cls, const std::string& alt) {
  return "<img class=\"" + std::string(cls) + "\" src=\"" + url(path) + "\" alt=\"" +
         escape_markup(alt) + "\">";
}

std::string metrics(const PairReport& p) {
  const DifferenceResult& d = p.difference;
  if (!p.error.empty()) return "<span class=\"problem\">" + escape_markup(p.error) + "</span>";
  if (!d.problem.empty()) return "<span class=\"problem\">" + escape_markup(d.problem) + "</span>";
  std::string m = "<dl>";
  auto item = [&](const std::string& name, const std::string& value) {
    m += "<dt>" + name + "</dt><dd>" + escape_markup(value) + "</dd>";
  };
  item("mean error", format_number(d.mean_error));
  item("RMS error", format_number(d.rms_error));
  item("PSNR", format_number(d.psnr) + " dB");
  std::string where;
  if (d.max_channel >= 0)
    where = " at (" + std::to_string(d.max_x) + ", " + std::to_string(d.max_y) + ", " +
            p.channels[std::size_t(d.max_channel)] + ")";
  item("max error", format_number(d.max_error) + where);
  item("over warn",
       std::to_string(d.warn_pixels) + " (" + format_number(d.warn_pixel_percent) + "%)");
  item("over fail",
       std::to_string(d.fail_pixels) + " (" + format_number(d.fail_pixel_percent) + "%)");
  if (p.flip)
    item("FLIP", "mean " + format_number(p.flip->mean) + ", weighted median " +
                     format_number(p.flip->weighted_median) + ", max " +
                     format_number(p.flip->max) + (p.flip_failed ? " (over --flip-fail)" : ""));
  if (p.statistical)
    item("statistical", format_number(p.statistical->accept_percent) + "% of pixels accept");
  return m + "</dl>";
}

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; background: #1e1e1e; color: #ddd; }
code { color: #fff; }
table { border-collapse: collapse; }
th, td { border-bottom: 1px solid #444; padding: 0.4em 0.8em; text-align: left;
         vertical-align: top; }
td.verdict { font-weight: bold; }
tr.PASS td.verdict { color: #6c6; }
tr.WARNING td.verdict { color: #eb4; }
tr.FAILURE td.verdict { color: #f55; }
img { width: 320px; image-rendering: pixelated; display: block; }
.swap { position: relative; cursor: pointer; }
.swap .ref, .swap:hover .new, .swap.pinned .new { display: none; }
.swap:hover .ref, .swap.pinned .ref { display: block; }
.swap .label { position: absolute; top: 4px; left: 4px; background: #000a; padding: 0 4px; }
dl { margin: 0; display: grid; grid-template-columns: auto auto; gap: 0 1em; }
dt { color: #999; } dd { margin: 0; }
.problem { color: #f55; }
)";

// A click pins the reference for screens without hover.
constexpr const char* kScript = R"(
for (const e of document.querySelectorAll('.swap'))
  e.addEventListener('click', () => e.classList.toggle('pinned'));
)";

}  // namespace

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string html_report(const SequenceReport& report, const std::filesystem::path& test_dir,
                        const std::filesystem::path& reference_dir, const CompareOptions& options) {
  int counts[3] = {0, 0, 0};
  for (const FrameReport& f : report.frames)
    ++counts[int(f.pair.verdict)];
  const Thresholds& t = options.thresholds;

  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>liondance compare: " + escape_markup(test_dir.string()) + " against " +
       escape_markup(reference_dir.string()) + "</title>\n<style>" + kStyle +
       "</style>\n</head>\n<body>\n";
  h += "<h1>liondance compare: " + std::string(verdict_name(report.verdict)) + "</h1>\n";
  h += "<p>New <code>" + escape_markup(test_dir.string()) + "</code> against reference <code>" +
       escape_markup(reference_dir.string()) + "</code>: " + std::to_string(report.frames.size()) +
       " frames, " + std::to_string(counts[0]) + " PASS, " + std::to_string(counts[1]) +
       " WARNING, " + std::to_string(counts[2]) + " FAILURE.</p>\n";
  if (!report.error.empty()) h += "<p>" + escape_markup(report.error) + ".</p>\n";

  // The settings, so the page says what it judged by
  std::string settings;
  if (options.statistical)
    settings = "statistical test: alpha " + format_number(options.statistical_options.alpha) +
               " (Sidak over pixels), pass at " +
               format_number(options.statistical_options.min_accept_percent) +
               "% of pixels accepting";
  else
    settings = "fail " + format_number(t.fail) + ", failpercent " + format_number(t.fail_percent) +
               ", hardfail " + format_number(t.hard_fail) + ", failrelative " +
               format_number(t.fail_relative) + "; warn " + format_number(t.warn) +
               ", warnpercent " + format_number(t.warn_percent) + ", hardwarn " +
               format_number(t.hard_warn) + ", warnrelative " + format_number(t.warn_relative);
  if (options.flip)
    settings += "; FLIP at " + format_number(options.flip_options.pixels_per_degree) +
                " pixels per degree, fail over " + format_number(options.flip_fail);
  h += "<p>Settings: " + escape_markup(settings) +
       ". Hover over (or click) an image to see the reference; the diff is |new &minus; "
       "reference| &times; 16.</p>\n";

  h += "<table>\n<tr><th>frame</th><th>result</th><th>new / reference</th><th>diff "
       "&times;16</th>";
  if (options.flip) h += "<th>FLIP</th>";
  h += "<th>metrics</th></tr>\n";
  for (const FrameReport& f : report.frames) {
    const char* verdict = verdict_name(f.pair.verdict);
    h += "<tr class=\"frame " + std::string(verdict) + "\"><td>" + escape_markup(f.name) +
         "</td><td class=\"verdict\">" + verdict + "</td><td>";
    if (!f.new_image.empty())
      h += "<div class=\"swap\">" + img(f.new_image, "new", "new " + f.name) +
           img(f.reference_image, "ref", "reference " + f.name) +
           "<span class=\"label new\">new</span><span class=\"label ref\">reference</span></div>";
    h += "</td><td>";
    if (!f.diff_image.empty()) h += img(f.diff_image, "diff", "difference " + f.name);
    h += "</td>";
    if (options.flip) {
      h += "<td>";
      if (!f.flip_image.empty()) h += img(f.flip_image, "flip", "FLIP " + f.name);
      h += "</td>";
    }
    h += "<td>" + metrics(f.pair) + "</td></tr>\n";
  }
  h += "</table>\n<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace liondance::compare
