#pragma once
// The shot's camera, lighting, render and output sections (internal to the shot library).

#include "shot/json_source.h"
#include "shot/shot.h"

namespace liondance::shot::detail {

// Fills shot.camera, .lighting, .render and .output from `root`; every field is optional.
void read_look(const JsonValue& root, Shot& shot);

}  // namespace liondance::shot::detail
