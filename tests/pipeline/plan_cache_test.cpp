#include "pipeline/plan_cache.h"

#include <gtest/gtest.h>

#include <stdlib.h>
#include "tests/temp_dir.h"

#include <sys/stat.h>

#include <fstream>
#include <iterator>
#include <string>

#include "core/fnv.h"
#include "planner/layout.h"

namespace liondance::pipeline {
namespace {

namespace fs = std::filesystem;

using test_support::TempDir;

shot::PlannerInput input(std::uint64_t seed) {
  const planner::Layout layout = planner::generate_layout({planner::LayoutKind::kGrid, 0, seed, 0});
  return {layout.piles, layout.start, layout.goal, {}, {}};
}

TEST(PlanCache, PlansOnceThenReadsTheSamePlanBack) {
  TempDir dir;
  const shot::PlannerInput in = input(1);
  const CachedPlan first = cached_plan(in, dir.path);
  ASSERT_EQ(first.plan.status, planner::PlanStatus::kFound);
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(fs::exists(first.file));
  const CachedPlan second = cached_plan(in, dir.path);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(second.plan.configurations, first.plan.configurations);
  EXPECT_EQ(second.plan.cost, first.plan.cost);
}

TEST(PlanCache, KeyFollowsEverythingThePlanDependsOn) {
  shot::PlannerInput a = input(1);
  const std::string key = plan_key(a);
  EXPECT_EQ(plan_key(input(1)), key);
  shot::PlannerInput b = a;
  b.limits.max_step *= 0.99;
  EXPECT_NE(plan_key(b), key);
  b = a;
  b.costs.climb += 0.1;
  EXPECT_NE(plan_key(b), key);
  b = a;
  b.piles[3].height += 0.001;
  EXPECT_NE(plan_key(b), key);
  b = a;
  std::swap(b.goal, b.start);
  EXPECT_NE(plan_key(b), key);
}

// The animation's caches key on this executable's bytes, not its file's time: the same build
// on every farm node shares them, whenever it was copied there.
TEST(PlanCache, TheExecutableIsKeyedByItsBytes) {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  ASSERT_FALSE(bytes.empty());
  Fnv1a h;
  h.add(bytes);
  const std::string digest = h.hex() + "-" + std::to_string(bytes.size());
  EXPECT_EQ(executable_digest(), digest);
  const std::string text = animation_key_text(input(1), {});
  EXPECT_EQ(text.substr(text.size() - digest.size()), digest) << text;
  // A later time on the same bytes keys alike (the digest is this process's, read once: the
  // time is what the old key held).
  struct stat st {};
  ASSERT_EQ(stat("/proc/self/exe", &st), 0);
  EXPECT_EQ(text.find(std::to_string(st.st_mtim.tv_sec)), std::string::npos) << text;
}

// The plan depends on the planner input alone (no rehearsal replans it for a rhythm): a new
// tempo reuses it, a new limit plans again.
TEST(PlanCache, ThePlannerInputIsTheKeyNotTheRhythm) {
  TempDir dir;
  shot::PlannerInput in = input(1);
  const CachedPlan a = cached_plan(in, dir.path);
  EXPECT_FALSE(a.from_cache);
  EXPECT_TRUE(cached_plan(in, dir.path).from_cache);
  in.limits.max_jump = 0.0;
  const CachedPlan b = cached_plan(in, dir.path);
  EXPECT_NE(a.file, b.file);
  EXPECT_FALSE(b.from_cache);
}

TEST(PlanCache, ACorruptOrForeignCacheFileIsReplacedNotTrusted) {
  TempDir dir;
  const shot::PlannerInput in = input(2);
  const CachedPlan good = cached_plan(in, dir.path);
  const std::string key = good.file.stem().string().substr(std::string("plan-").size());
  for (const std::string& junk :
       {std::string("liondance-plan ") + key + " 3 1.0\n0 1 2 3\n", std::string(""),
        std::string("liondance-plan 0000000000000000 1 0\n0 0 0 0\nend\n")}) {
    std::ofstream(good.file, std::ios::trunc) << junk;
    const CachedPlan again = cached_plan(in, dir.path);
    EXPECT_FALSE(again.from_cache) << junk;
    EXPECT_EQ(again.plan.configurations, good.plan.configurations);
    EXPECT_TRUE(cached_plan(in, dir.path).from_cache) << "rewritten whole";
  }
}

}  // namespace
}  // namespace liondance::pipeline
