#include "shot/field_reader.h"

#include <algorithm>

namespace liondance::shot::detail {

void Problems::raise(const std::string& file) const {
  std::vector<ShotProblem> sorted = list_;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const ShotProblem& a, const ShotProblem& b) { return a.line < b.line; });
  throw ShotError(file, std::move(sorted), total_);
}

namespace {

char lower(char c) {
  return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c;
}

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of two
// neighbours ("stpe" -> "step") each cost one.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> before(m + 1), previous(m + 1), current(m + 1);
  for (std::size_t j = 0; j <= m; ++j)
    previous[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const bool same = lower(a[i - 1]) == lower(b[j - 1]);
      current[j] =
          std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (same ? 0 : 1)});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        current[j] = std::min(current[j], before[j - 2] + 1);
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[m];
}

}  // namespace

std::string closest_name(std::string_view name, const std::vector<std::string_view>& known) {
  // Close: a few edits, never all of the shorter name's letters.
  const std::size_t allowed = std::max<std::size_t>(2, name.size() / 3);
  std::string_view best;
  std::size_t best_distance = allowed + 1;
  for (std::string_view k : known) {
    const std::size_t gap =
        k.size() > name.size() ? k.size() - name.size() : name.size() - k.size();
    if (gap > allowed) continue;  // the distance is at least the gap: skip long names cheaply
    const std::size_t d = edit_distance(name, k);
    if (d < best_distance && d < std::min(name.size(), k.size())) {
      best = k;
      best_distance = d;
    }
  }
  if (!best.empty()) return std::string(best);
  // The name without its unit: "azimuth" for "azimuth_degrees".
  for (std::string_view k : known)
    if (name.size() >= 3 && k.size() > name.size() && k.substr(0, name.size()) == name &&
        k[name.size()] == '_')
      return std::string(k);
  return "";
}

std::string unknown_name_problem(const char* what, std::string_view name,
                                 const std::vector<std::string_view>& known) {
  // A name longer than any known one is shown in part: the pointer has all of it.
  const std::string shown =
      name.size() <= 64 ? std::string(name) : std::string(name.substr(0, 60)) + "...";
  std::string out = std::string("unknown ") + what + " \"" + shown + "\"";
  const std::string suggestion = closest_name(name, known);
  if (!suggestion.empty()) return out + " (did you mean \"" + suggestion + "\"?)";
  std::string list;
  for (std::string_view k : known)
    list += (list.empty() ? "" : ", ") + std::string(k);
  return out + " (known: " + list + ")";
}

}  // namespace liondance::shot::detail
