#include "cli/rehearsal_summary.h"

#include <fmt/format.h>

namespace liondance::cli {

std::string rehearsal_summary(const anim::Rehearsal& r) {
  const auto plural = [](auto n) { return n == 1 ? "" : "s"; };
  std::string out;
  if (r.rounds == 0 && r.faulty_samples == 0)
    out = "; rehearsed: performs cleanly";
  else
    out = fmt::format("; rehearsed: {} replan{} round {} step{}, {} faulty samples left (of {})",
                      r.rounds, plural(r.rounds), r.avoided.size(), plural(r.avoided.size()),
                      r.faulty_samples, r.first_faulty_samples);
  if (r.grip_rounds > 0)
    out +=
        fmt::format(", {} grip replan{}: hands off the waist in {} samples (of {})", r.grip_rounds,
                    plural(r.grip_rounds), r.off_waist_samples, r.first_off_waist_samples);
  return out;
}

}  // namespace liondance::cli
