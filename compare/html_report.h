#pragma once
// The self-contained HTML page of a sequence comparison: one row per frame with its verdict,
// metrics, a thumbnail that flips between new and reference on hover, and the diff image.

#include <filesystem>
#include <string>

#include "compare/compare.h"

namespace liondance::compare {

// The page for `report` (image links are taken relative to the page's folder as they are).
std::string html_report(const SequenceReport& report, const std::filesystem::path& test_dir,
                        const std::filesystem::path& reference_dir, const CompareOptions& options);

// "1e-06", "0.25", "inf": shortest form with 6 significant digits.
std::string format_number(double value);

}  // namespace liondance::compare
