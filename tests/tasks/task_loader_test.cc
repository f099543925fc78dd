// The task-file loader: every shipped file loads, and bad files fail with file, line, field
// and value in the message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "core/error.h"
#include "core/paths.h"
#include "sim/tasks/task_registry.h"
#include "sim/tasks/task_spec.h"

namespace foresight::sim {
namespace {

CategoryCatalog TestCatalog() {
  CategoryCatalog c;
  static const std::set<std::string> kObjects = {"akita_black_bowl", "plate", "cookies"};
  static const std::set<std::string> kFixtures = {"wooden_cabinet", "flat_stove"};
  c.has_category = [](const std::string& cat) {
    return kObjects.count(cat) > 0 || kFixtures.count(cat) > 0;
  };
  c.is_fixture = [](const std::string& cat) { return kFixtures.count(cat) > 0; };
  c.has_region = [](const std::string& cat, const std::string& region) {
    if (cat == "wooden_cabinet") {
      return region == "top_region" || region == "middle_region" || region == "bottom_region" ||
             region == "top_side";
    }
    return cat == "flat_stove" && region == "cook_region";
  };
  return c;
}

constexpr char kGood[] = R"(suite: libero_spatial
index: 3
libero_file: pick_up_the_black_bowl_on_the_cookie_box_and_place_it_on_the_plate
instruction: pick up the black bowl on the cookie box and place it on the plate
arena: tabletop
max_steps: 220
shrink_regions_by_radius: true
regions:
  plate_region: {x: [0.05, 0.07], y: [0.19, 0.21]}
  box_region: {x: [0.06, 0.08], y: [0.02, 0.04]}
  cabinet_region: {x: [0.02, 0.04], y: [-0.28, -0.26], yaw: [2.6614, 2.7242]}
  stove_front_region: {x: [-0.09, -0.01], y: [0.17, 0.25]}
fixtures:
  - {name: wooden_cabinet_1, category: wooden_cabinet, on: main_table/cabinet_region}
objects:
  - {name: akita_black_bowl_1, category: akita_black_bowl, on: cookies_1}
  - {name: cookies_1, category: cookies, on: main_table/box_region}
  - {name: akita_black_bowl_2, category: akita_black_bowl, in: wooden_cabinet_1/top_region}
  - {name: plate_1, category: plate, on: main_table/plate_region}
init:
  - [Open, wooden_cabinet_1/top_region]
goal:
  - [On, akita_black_bowl_1, plate_1]
  - [On, plate_1, main_table/stove_front_region]
)";

// Each test writes into its own folder: ctest runs the tests of this file in parallel.
std::string WriteTask(const std::string& text, const std::string& name = "03_test.yaml") {
  const std::string dir = ::testing::TempDir() + "task_loader_test_" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Replaces the first occurrence of `from` in the good file and returns the load error.
std::string ErrorWith(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = WriteTask(text);
  try {
    LoadTaskFile(path, TestCatalog());
  } catch (const Error& e) {
    return e.what();
  }
  return "<no error>";
}

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << haystack

TEST(TaskLoaderTest, LoadsAGoodFile) {
  const TaskSpec t = LoadTaskFile(WriteTask(kGood), TestCatalog());
  EXPECT_EQ(t.id, "libero_spatial/03_test");
  EXPECT_EQ(t.table, "main_table");
  ASSERT_EQ(t.objects.size(), 4u);
  EXPECT_EQ(t.objects[0].placement.kind, Placement::Kind::kOnInstance);
  EXPECT_EQ(t.objects[1].placement.kind, Placement::Kind::kOnTableRegion);
  EXPECT_EQ(t.objects[1].placement.target, "box_region");
  EXPECT_EQ(t.objects[2].placement.kind, Placement::Kind::kInSite);
  ASSERT_TRUE(t.FindRegion("cabinet_region")->yaw_rad.has_value());
  EXPECT_DOUBLE_EQ((*t.FindRegion("cabinet_region")->yaw_rad)[1], 2.7242);
  ASSERT_EQ(t.goal.size(), 2u);
  EXPECT_EQ(AtomToString(t.goal[1]), "(On plate_1 main_table/stove_front_region)");
}

TEST(TaskLoaderTest, ErrorsNameFileLineFieldAndValue) {
  std::string e = ErrorWith("category: cookies", "category: cookie_jar");
  EXPECT_HAS(e, "03_test.yaml:17: field 'objects[1].category'");
  EXPECT_HAS(e, "unknown category 'cookie_jar'");

  e = ErrorWith("[On, akita_black_bowl_1, plate_1]", "[Above, akita_black_bowl_1, plate_1]");
  EXPECT_HAS(e, ":23: field 'goal[0]'");
  EXPECT_HAS(e, "unknown predicate 'Above'");

  e = ErrorWith("[On, akita_black_bowl_1, plate_1]", "[On, akita_black_bowl_3, plate_1]");
  EXPECT_HAS(e, ":23: field 'goal[0]'");
  EXPECT_HAS(e, "unknown instance 'akita_black_bowl_3'");

  e = ErrorWith("x: [0.05, 0.07]", "x: [0.07, 0.05]");
  EXPECT_HAS(e, ":9: field 'regions.plate_region.x'");
  EXPECT_HAS(e, "bad range [0.07, 0.05]: min > max");

  e = ErrorWith("yaw: [2.6614, 2.7242]", "yaw: [2.7242, 2.6614]");
  EXPECT_HAS(e, "field 'regions.cabinet_region.yaw'");

  e = ErrorWith("max_steps: 220", "max_step: 220");
  EXPECT_HAS(e, ":6: unknown field 'max_step'");

  e = ErrorWith("on: main_table/plate_region}", "on: main_table/plate_region, colour: red}");
  EXPECT_HAS(e, "unknown field 'objects[3].colour'");

  e = ErrorWith("max_steps: 220", "max_steps: many");
  EXPECT_HAS(e, "field 'max_steps'");
  EXPECT_HAS(e, "'many'");
}

TEST(TaskLoaderTest, RejectsInconsistentTasks) {
  EXPECT_HAS(ErrorWith("on the plate\n", "onto the plate\n"),
             "differs from the instruction LIBERO derives");
  EXPECT_HAS(ErrorWith("on: main_table/box_region", "on: main_table/box_regio"),
             "unknown table region 'main_table/box_regio'");
  EXPECT_HAS(ErrorWith("in: wooden_cabinet_1/top_region", "in: wooden_cabinet_1/attic"),
             "category 'wooden_cabinet' has no region 'attic'");
  EXPECT_HAS(ErrorWith("name: plate_1", "name: cookies_1"), "duplicate instance 'cookies_1'");
  EXPECT_HAS(ErrorWith("category: wooden_cabinet", "category: plate"),
             "is a movable object: list it under objects");
  EXPECT_HAS(ErrorWith("[Open, wooden_cabinet_1/top_region]", "[Open, plate_1]"),
             "'plate_1' is not an articulated fixture");
  EXPECT_HAS(
      ErrorWith("[Open, wooden_cabinet_1/top_region]", "[Close, wooden_cabinet_1/top_region]"),
      "initial states can only sample Open or TurnOn");
  EXPECT_HAS(ErrorWith("[On, akita_black_bowl_1, plate_1]", "[In, akita_black_bowl_1, plate_1]"),
             "must be a region");
  EXPECT_HAS(ErrorWith("on: main_table/box_region", "on: akita_black_bowl_1"), "placement cycle");
  EXPECT_HAS(ErrorWith("index: 3", "index: 4"), "must start with the two-digit index (4)");
  EXPECT_HAS(ErrorWith("arena: tabletop", "arena: moon"), "unknown arena 'moon'");
}

TEST(TaskLoaderTest, InstructionFromLiberoFileDropsTheScenePrefix) {
  EXPECT_EQ(InstructionFromLiberoFile("KITCHEN_SCENE10_put_the_butter_at_the_back"),
            "put the butter at the back");
  EXPECT_EQ(InstructionFromLiberoFile("LIVING_ROOM_SCENE2_put_both"), "put both");
  EXPECT_EQ(InstructionFromLiberoFile("open_the_middle_drawer_of_the_cabinet"),
            "open the middle drawer of the cabinet");
}

// The shipped tasks, checked without the asset library (task_registry_test covers that).
TEST(TaskLoaderTest, TheFortyShippedTasksLoadInSuiteOrder) {
  const auto tasks = LoadTaskDirectory(RepoPath("scenes/tasks"), CategoryCatalog{});
  ASSERT_EQ(tasks.size(), 40u);
  const std::vector<std::string> suites = {"libero_spatial", "libero_object", "libero_goal",
                                           "libero_10"};
  const std::vector<int> steps = {220, 280, 300, 520};
  for (size_t i = 0; i < tasks.size(); ++i) {
    EXPECT_EQ(tasks[i].suite, suites[i / 10]) << tasks[i].file;
    EXPECT_EQ(tasks[i].index, static_cast<int>(i % 10)) << tasks[i].file;
    EXPECT_EQ(tasks[i].max_steps, steps[i / 10]) << tasks[i].file;
    EXPECT_EQ(tasks[i].shrink_regions_by_radius, i < 30) << tasks[i].file;
  }
  EXPECT_EQ(tasks[0].instruction,
            "pick up the black bowl between the plate and the ramekin and place it on the plate");
  EXPECT_EQ(tasks[27].instruction, "turn on the stove");
  EXPECT_EQ(AtomToString(tasks[27].goal[0]), "(TurnOn flat_stove_1)");
  EXPECT_EQ(tasks[39].instruction, "put the yellow and white mug in the microwave and close it");
  EXPECT_EQ(tasks[39].goal.size(), 2u);
}

}  // namespace
}  // namespace foresight::sim
