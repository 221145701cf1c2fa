#include "planner/plan_svg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace liondance::planner {
namespace {

// A 2-wide lane of `rows` rows, 0.7 m apart along x, feet 0.6 m apart across.
Piles lane(int rows) {
  Piles piles;
  for (int i = 0; i < rows; ++i)
    for (int side = 0; side < 2; ++side)
      piles.push_back({0.7 * i, side == 0 ? 0.3 : -0.3, 1.2 + 0.1 * i, 0.19});
  return piles;
}
PileIndex at(int row, int side) {
  return PileIndex(2 * row + side);
}  // side 0 left, 1 right

// The lion walks the lane one leg at a time: head on rows 2.., tail two rows behind.
std::vector<Configuration> walk(int rows) {
  Configuration q{{at(2, 0), at(2, 1), at(0, 0), at(0, 1)}};
  std::vector<Configuration> plan{q};
  for (int row = 3; row < rows; ++row) {
    for (int leg : {kHeadLeft, kTailLeft, kHeadRight, kTailRight}) {
      q[leg] = leg < 2 ? at(row, leg % 2) : at(row - 2, leg % 2);
      plan.push_back(q);
    }
  }
  return plan;
}

// Balanced tags with one root element <svg>; entities only of the XML kind.
::testing::AssertionResult well_formed(const std::string& svg) {
  std::vector<std::string> stack;
  int roots = 0;
  for (std::size_t i = 0; i < svg.size(); ++i) {
    if (svg[i] == '&') {
      static const std::regex entity("^&(amp|lt|gt|quot|apos|#[0-9]+|#x[0-9a-fA-F]+);");
      if (!std::regex_search(svg.substr(i, 12), entity))
        return ::testing::AssertionFailure() << "bare & at " << i;
      continue;
    }
    if (svg[i] != '<') continue;
    std::size_t end = svg.find('>', i);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unclosed < at " << i;
    std::string tag = svg.substr(i + 1, end - i - 1);
    i = end;
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name)
        return ::testing::AssertionFailure()
               << "</" << name << "> closes " << (stack.empty() ? "nothing" : stack.back());
      stack.pop_back();
      continue;
    }
    std::string name = tag.substr(0, tag.find_first_of(" \n\t/"));
    if (stack.empty()) ++roots;
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) return ::testing::AssertionFailure() << "<" << stack.back() << "> open";
  if (roots != 1) return ::testing::AssertionFailure() << roots << " root elements";
  return ::testing::AssertionSuccess();
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1))
    ++n;
  return n;
}

struct MarkInfo {
  int leg;
  int pile;
  std::vector<std::string> labels;
  double cx, cy, r;
};

std::vector<MarkInfo> marks(const std::string& svg) {
  static const std::regex re(
      "<g class=\"mark leg([1-4])\" data-pile=\"([0-9]+)\" data-steps=\"([^\"]*)\">"
      "<circle cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\" r=\"([0-9.]+)\"");
  std::vector<MarkInfo> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator();
       ++it) {
    MarkInfo m{std::stoi((*it)[1]), std::stoi((*it)[2]), {},
               std::stod((*it)[4]), std::stod((*it)[5]), std::stod((*it)[6])};
    std::string labels = (*it)[3];
    for (std::size_t p = 0; p <= labels.size();) {
      std::size_t q = labels.find(',', p);
      if (q == std::string::npos) q = labels.size();
      m.labels.push_back(labels.substr(p, q - p));
      p = q + 1;
    }
    out.push_back(m);
  }
  return out;
}

SvgOptions titled(std::string title) {
  SvgOptions o;
  o.title = std::move(title);
  return o;
}

std::string trimmed_end(const std::string& s) {
  std::size_t e = s.find_last_not_of(" \n\r\t");
  return s.substr(0, e + 1);
}

TEST(PlanSvg, FieldOnlyIsWellFormedWithOneCirclePerPile) {
  Piles piles = lane(5);
  std::string svg = plan_svg(piles, {});
  EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0);
  EXPECT_TRUE(trimmed_end(svg).ends_with("</svg>"));
  EXPECT_TRUE(well_formed(svg));
  EXPECT_EQ(count(svg, "class=\"pile\""), int(piles.size()));
  EXPECT_EQ(count(svg, "class=\"mark "), 0);
  EXPECT_NE(svg.find("viewBox=\"0 0 "), std::string::npos);
}

TEST(PlanSvg, PlanShowsLegColoursAndNumbersEveryFootstep) {
  Piles piles = lane(7);
  std::vector<Configuration> plan = walk(7);
  std::string svg = plan_svg(piles, plan, titled("walk"));
  ASSERT_TRUE(well_formed(svg));
  EXPECT_EQ(count(svg, "class=\"pile\""), int(piles.size()));
  for (int k = 0; k < kLegCount; ++k) {
    EXPECT_NE(svg.find(leg_colour(k)), std::string::npos) << leg_name(k);
    EXPECT_NE(svg.find("class=\"path leg" + std::to_string(k + 1) + "\""), std::string::npos);
  }
  EXPECT_NE(svg.find("class=\"start\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"goal\""), std::string::npos);

  // Every footstep 1..N appears exactly once, on the leg and plate it landed on; four starts.
  std::map<int, std::pair<int, int>> landed;  // step -> (leg, pile)
  for (std::size_t i = 1; i < plan.size(); ++i)
    for (int k = 0; k < kLegCount; ++k)
      if (plan[i][k] != plan[i - 1][k]) landed[int(i)] = {k + 1, int(plan[i][k])};
  int starts = 0;
  std::map<int, std::pair<int, int>> shown;
  for (const MarkInfo& m : marks(svg)) {
    for (const std::string& l : m.labels) {
      if (l == "S") {
        ++starts;
        continue;
      }
      EXPECT_TRUE(shown.emplace(std::stoi(l), std::pair{m.leg, m.pile}).second) << l;
    }
  }
  EXPECT_EQ(starts, kLegCount);
  EXPECT_EQ(shown, landed);
  EXPECT_EQ(int(shown.size()), int(plan.size()) - 1);
}

// A dancer's jump (both its feet move in one transition) is drawn as an arc for each of those
// legs; steps stay straight. Here the head dancer jumps one row and the tail dancer two.
TEST(PlanSvg, JumpsAreArcsAndStepsAreStraight) {
  Piles piles = lane(6);
  Configuration q{{at(2, 0), at(2, 1), at(0, 0), at(0, 1)}};
  std::vector<Configuration> plan{q};
  q[kHeadLeft] = at(3, 0);  // a step
  plan.push_back(q);
  q[kHeadLeft] = at(4, 0);  // the head dancer's jump
  q[kHeadRight] = at(4, 1);
  plan.push_back(q);
  q[kTailLeft] = at(2, 0);  // the tail dancer's jump
  q[kTailRight] = at(2, 1);
  plan.push_back(q);
  const std::string svg = plan_svg(piles, plan);
  ASSERT_TRUE(well_formed(svg));
  const std::regex path("<path class=\"path leg(\\d)\"[^>]* d=\"([^\"]*)\" data-jumps=\"(\\d+)\"");
  std::map<int, std::pair<int, int>> found;  // leg -> (arcs drawn, data-jumps)
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator();
       ++it) {
    const std::string d = (*it)[2];
    found[std::stoi((*it)[1])] = {int(std::count(d.begin(), d.end(), 'Q')), std::stoi((*it)[3])};
  }
  EXPECT_EQ(found[1], std::pair(1, 1));  // stepped, then jumped
  EXPECT_EQ(found[2], std::pair(1, 1));
  EXPECT_EQ(found[3], std::pair(1, 1));
  EXPECT_EQ(found[4], std::pair(1, 1));
  // Leg 1's step is a straight segment before its arc.
  const std::size_t leg1 = svg.find("class=\"path leg1\"");
  const std::size_t line = svg.find(" L", leg1), arc = svg.find(" Q", leg1);
  EXPECT_LT(line, arc);
}

TEST(PlanSvg, MarkersOfDifferentLegsOnOnePlateDoNotOverlap) {
  Piles piles = lane(8);
  std::string svg = plan_svg(piles, walk(8));
  std::vector<MarkInfo> ms = marks(svg);
  int shared = 0;
  for (std::size_t a = 0; a < ms.size(); ++a) {
    for (std::size_t b = a + 1; b < ms.size(); ++b) {
      if (ms[a].pile != ms[b].pile) continue;
      ASSERT_NE(ms[a].leg, ms[b].leg) << "one marker per leg and plate";
      ++shared;
      double d = std::hypot(ms[a].cx - ms[b].cx, ms[a].cy - ms[b].cy);
      EXPECT_GE(d, ms[a].r + ms[b].r) << "legs " << ms[a].leg << ", " << ms[b].leg;
    }
  }
  EXPECT_GT(shared, 0) << "the tail follows the head onto its plates";
}

TEST(PlanSvg, TitleIsEscaped) {
  std::string svg = plan_svg(lane(3), {}, titled("a<b&c \"q\""));
  EXPECT_TRUE(well_formed(svg));
  EXPECT_NE(svg.find("a&lt;b&amp;c &quot;q&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("a<b&c"), std::string::npos);
}

TEST(PlanSvg, YPointsUpOnThePage) {
  Piles piles{{0.0, 0.0, 1.0, 0.19}, {0.0, 2.0, 1.0, 0.19}};
  std::string svg = plan_svg(piles, {});
  static const std::regex re("class=\"pile\" cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\"");
  std::vector<double> cy;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator();
       ++it)
    cy.push_back(std::stod((*it)[2]));
  ASSERT_EQ(cy.size(), 2u);
  EXPECT_GT(cy[0], cy[1]) << "the pile at larger world y is higher on the page";
  EXPECT_NEAR(cy[0] - cy[1], 2.0 * 120.0, 0.02);
}

TEST(PlanSvg, IsDeterministic) {
  Piles piles = lane(6);
  std::vector<Configuration> plan = walk(6);
  EXPECT_EQ(plan_svg(piles, plan, titled("x")), plan_svg(piles, plan, titled("x")));
}

TEST(PlanSvg, RejectsPilesBeyondTheField) {
  EXPECT_THROW(plan_svg(lane(2), {Configuration{{0, 1, 2, 9}}}), std::out_of_range);
}

}  // namespace
}  // namespace liondance::planner
