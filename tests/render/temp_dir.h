#pragma once
// The render tests' temporary directory: the shared one (tests/temp_dir.h).

#include "tests/temp_dir.h"

namespace liondance::render {
using TempDir = test_support::TempDir;
}  // namespace liondance::render
