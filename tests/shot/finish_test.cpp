// lion.finish: read, written back in the planner input (the plan cache's key), refused when bad.

#include <gtest/gtest.h>

#include <string>

#include "shot/shot.h"

namespace liondance::shot {
namespace {

std::string with_finish(const std::string& finish) {
  return "{\n  \"layout\": {\"kind\": \"grid\", \"seed\": 1},\n  \"lion\": {\n    \"finish\": " +
         finish + "\n  }\n}\n";
}

TEST(ShotFinish, ReadsAndWritesBack) {
  EXPECT_EQ(parse_shot(R"({"layout": {}})", "none.json").planner.finish, planner::Finish::kNone);
  const Shot shot = parse_shot(with_finish("\"high_stand\""), "stand.json");
  EXPECT_EQ(shot.planner.finish, planner::Finish::kHighStand);
  const std::string text = planner_input_json(shot.planner);
  EXPECT_NE(text.find("\"finish\": \"high_stand\""), std::string::npos) << text;
  EXPECT_EQ(parse_shot(text, "back.json").planner.finish, planner::Finish::kHighStand);
  // Left out when none: the keys of shots without it stay what they were.
  const Shot plain = parse_shot(with_finish("\"none\""), "plain.json");
  EXPECT_EQ(planner_input_json(plain.planner).find("finish"), std::string::npos);
}

TEST(ShotFinish, ABadValueNamesThePointerAndLine) {
  for (const char* bad : {"\"high-stand\"", "1", "null"}) {
    try {
      parse_shot(with_finish(bad), "bad.json");
      FAIL() << bad;
    } catch (const ShotError& e) {
      EXPECT_EQ(e.pointer(), "/lion/finish") << e.what();
      EXPECT_EQ(e.line(), 4) << e.what();
    }
  }
}

}  // namespace
}  // namespace liondance::shot
