#pragma once
// Whole-number option values read strictly: CLI11 2.1 reads unsigned options with strtoull
// base 0, so "-1" wraps to a huge count and "010" is octal.

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>

namespace liondance::cli {

// Decimal digits only (no sign, no spaces); nullopt when malformed or out of range.
inline std::optional<std::uint64_t> parse_count(const std::string& text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace liondance::cli
