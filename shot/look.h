#pragma once
// The shot's camera, lighting, render and output sections (internal to the shot library).

#include "shot/field_reader.h"
#include "shot/json_source.h"
#include "shot/shot.h"

namespace liondance::shot::detail {

// Fills shot.camera, .lighting, .render and .output from `root`; every field is optional.
// Each problem goes into `problems`.
void read_look(const JsonValue& root, Shot& shot, Problems& problems);

}  // namespace liondance::shot::detail
