#include "render/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace lr = liondance::render;

namespace {

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buffer[256];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
    s.append(buffer, n);
  return s;
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(lr::format_duration(7), "0:07");
  EXPECT_EQ(lr::format_duration(123), "2:03");
  EXPECT_EQ(lr::format_duration(3723), "1:02:03");
  EXPECT_EQ(lr::format_duration(-1), "--:--");
}

TEST(Progress, EstimatesTheRemainingTimeFromTheRateSoFar) {
  EXPECT_DOUBLE_EQ(lr::estimate_remaining(25, 100, 10), 30);
  EXPECT_DOUBLE_EQ(lr::estimate_remaining(100, 100, 10), 0);
  EXPECT_LT(lr::estimate_remaining(0, 100, 10), 0);
}

TEST(Progress, PlainLinesOncePerTenPercentWithEta) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  EXPECT_FALSE(lr::is_terminal(f));
  double now = 0;
  lr::ProgressReporter r(f, "frame 1", false, [&] { return now; });
  for (int done = 1; done <= 100; ++done) {
    now = done * 0.5;  // 2 samples per second
    r.update(uint64_t(done), 100);
  }
  r.finish();
  const std::string out = read_all(f);
  std::fclose(f);
  int lines = 0;
  for (char c : out)
    lines += c == '\n';
  EXPECT_EQ(lines, 12);  // 0%, 10%, ..., 100%, then the final line
  EXPECT_NE(out.find("frame 1  50% (50/100 samples) elapsed 0:25 ETA 0:25"), std::string::npos)
      << out;
  EXPECT_NE(out.find("done in 0:50"), std::string::npos);
  EXPECT_EQ(out.find('\r'), std::string::npos);
}

TEST(Progress, TerminalBarRedrawsInPlace) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  double now = 0;
  lr::ProgressReporter r(f, "render", true, [&] { return now; });
  now = 10;
  r.update(50, 100);
  r.update(50, 100);  // unchanged: not redrawn
  now = 20;
  r.update(100, 100);
  r.finish();
  const std::string out = read_all(f);
  std::fclose(f);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\r'), 2);
  EXPECT_NE(out.find(" 50% ETA 0:10"), std::string::npos) << out;
  EXPECT_NE(out.find("[########################################] 100%"), std::string::npos);
}

}  // namespace
