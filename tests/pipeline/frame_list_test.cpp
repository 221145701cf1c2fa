#include "pipeline/frame_list.h"

#include <gtest/gtest.h>

namespace liondance::pipeline {
namespace {

using V = std::vector<int>;

TEST(FrameList, RangesStepsListsAndReverse) {
  EXPECT_EQ(parse_frame_list("7"), V({7}));
  EXPECT_EQ(parse_frame_list("1-5"), V({1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_frame_list("1-10x3"), V({1, 4, 7, 10}));
  EXPECT_EQ(parse_frame_list("1-11x3"), V({1, 4, 7, 10}));  // the step need not land on B
  EXPECT_EQ(parse_frame_list("5-1"), V({5, 4, 3, 2, 1}));
  EXPECT_EQ(parse_frame_list("10-1x4"), V({10, 6, 2}));
  EXPECT_EQ(parse_frame_list("3,5-7,47"), V({3, 5, 6, 7, 47}));
  EXPECT_EQ(parse_frame_list("1-9x4,2,130-128"), V({1, 5, 9, 2, 130, 129, 128}));
  EXPECT_EQ(parse_frame_list(" 1-3 , 9 "), V({1, 2, 3, 9})) << "spaces round items are allowed";
  EXPECT_EQ(parse_frame_list("0-2"), V({0, 1, 2}));
}

TEST(FrameList, TheIssuesExample) {
  EXPECT_EQ(parse_frame_list("1-100x2,120,130-125"), [] {
    V v;
    for (int f = 1; f <= 99; f += 2)
      v.push_back(f);
    v.push_back(120);
    for (int f = 130; f >= 125; --f)
      v.push_back(f);
    return v;
  }());
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse_frame_list(text, 1000);
    ADD_FAILURE() << "no error for \"" << text << "\"";
  } catch (const FrameListError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "for \"" << text << "\": " << e.what();
  }
}

TEST(FrameList, BadListsNameTheItem) {
  expect_error("", "empty frame list");
  expect_error("1,,2", "empty item");
  expect_error("1-5,", "empty item");
  expect_error("1-5,3", "frame 3 is already in item \"1-5\"");
  expect_error("4,4", "frame 4 is already");
  expect_error("-3", "negative");
  expect_error("1--3", "range");
  expect_error("1-10x0", "at least 1");
  expect_error("1-10x", "step");
  expect_error("5x2", "a step needs a range");
  expect_error("a-b", "\"a-b\"");
  expect_error("1.5", "\"1.5\"");
  expect_error("1-100000", "more than 1000 frames");
  expect_error("99999999999", "\"99999999999\"");
}

// Numbers past int's range (and far past it) say the limit instead of "not a frame number".
TEST(FrameList, NumbersBeyondTheLimitSayTheLimit) {
  expect_error("99999999999", "frame numbers must be at most 999999999");
  expect_error("3000000000", "frame numbers must be at most 999999999");
  expect_error("1-2147483648", "frame numbers must be at most 999999999");
  expect_error("99999999999999999999999999", "frame numbers must be at most 999999999");
  expect_error("1-5x99999999999", "the step must be at most 999999999");
  expect_error("+5", "expected a frame number");
  EXPECT_EQ(parse_frame_list("999999999"), V({999999999}));
  EXPECT_EQ(parse_frame_list("999999998-999999999"), V({999999998, 999999999}));
}

TEST(FrameList, FormatFoldsRunsAndRoundTrips) {
  EXPECT_EQ(format_frame_list({1, 2, 3, 4}), "1-4");
  EXPECT_EQ(format_frame_list({1, 3, 5, 9}), "1-5x2,9");
  EXPECT_EQ(format_frame_list({7}), "7");
  EXPECT_EQ(format_frame_list({5, 4, 3}), "5,4,3");
  for (const char* text : {"1-100x2,120,130-125", "3,5-10,47", "1-612x13", "10-1"}) {
    const V frames = parse_frame_list(text);
    EXPECT_EQ(parse_frame_list(format_frame_list(frames)), frames) << text;
  }
}

}  // namespace
}  // namespace liondance::pipeline
