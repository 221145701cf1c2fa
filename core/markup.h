#pragma once
// Text for XML and HTML (the plan's SVG, the comparison report): the five special characters as
// entities, control characters XML 1.0 forbids as spaces.

#include <string>
#include <string_view>

namespace liondance {

std::string escape_markup(std::string_view text);

}  // namespace liondance
