#include "core/fnv.h"

#include <gtest/gtest.h>

#include "core/markup.h"

namespace liondance {
namespace {

// The published FNV-1a 64-bit test vectors; split input hashes as the whole.
TEST(Fnv1a, PublishedVectorsAndIncrementalInput) {
  EXPECT_EQ(Fnv1a().hex(), "cbf29ce484222325");
  Fnv1a a;
  a.add("a");
  EXPECT_EQ(a.hex(), "af63dc4c8601ec8c");
  Fnv1a foobar;
  foobar.add("foobar");
  EXPECT_EQ(foobar.value(), 0x85944171f73967e8ull);
  Fnv1a split;
  split.add("foo");
  split.add("bar", 3);
  EXPECT_EQ(split.value(), foobar.value());
}

TEST(Markup, EscapesTheSpecialCharactersAndControls) {
  EXPECT_EQ(escape_markup("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  EXPECT_EQ(escape_markup(std::string("x\x01y\tz")), "x y\tz");
}

}  // namespace
}  // namespace liondance
