// Demo generation resumes after an interruption and ends with the same file content as an
// uninterrupted run.
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/demos/demo_generator.h"
#include "sim/tasks/task_registry.h"

namespace foresight::sim {
namespace {

namespace fs = std::filesystem;

TEST(DemoResume, InterruptedRunResumesToIdenticalContent) {
  const TaskSpec& task = FindTask("libero_spatial/0");
  const fs::path base =
      fs::temp_directory_path() / ("foresight_resume_" + std::to_string(::getpid()));
  fs::remove_all(base);
  DemoGenOptions o;
  o.per_task = 3;
  o.image_size = 32;
  o.jobs = 1;
  // Uninterrupted.
  o.out_dir = (base / "full").string();
  DemoGenReport full = GenerateDemos({&task}, o);
  ASSERT_TRUE(full.incomplete.empty());
  // Interrupted after 2 attempts, then resumed.
  o.out_dir = (base / "resumed").string();
  o.stop_after_attempts = 2;
  DemoGenReport first = GenerateDemos({&task}, o);
  EXPECT_EQ(first.attempts, 2);
  ASSERT_EQ(first.incomplete.size(), 1u);
  EXPECT_FALSE(fs::exists(DemoFilePath(task, o.out_dir)));
  o.stop_after_attempts = -1;
  DemoGenReport second = GenerateDemos({&task}, o);
  EXPECT_TRUE(second.incomplete.empty());
  EXPECT_EQ(first.attempts + second.attempts, full.attempts);

  DemoReader a(DemoFilePath(task, (base / "full").string()));
  DemoReader b(DemoFilePath(task, o.out_dir));
  EXPECT_EQ(a.info(), b.info());
  ASSERT_EQ(a.demos().size(), 3u);
  ASSERT_EQ(a.demos(), b.demos());
  for (const auto& name : a.demos()) {
    const DemoEpisode x = a.Read(name), y = b.Read(name);
    EXPECT_TRUE(x == y) << name;
    EXPECT_EQ(x.dones.back(), 1);
    EXPECT_EQ(x.agentview_rgb.size(), static_cast<size_t>(x.num_samples) * 32 * 32 * 3);
  }

  // Starting the init-state stream later gives the same episodes as the full run's at those
  // init states, in a parts directory of its own.
  o.out_dir = (base / "from2").string();
  o.first_init = 2;
  o.per_task = 1;
  DemoGenReport from2 = GenerateDemos({&task}, o);
  ASSERT_TRUE(from2.incomplete.empty());
  DemoReader c(DemoFilePath(task, o.out_dir));
  ASSERT_EQ(c.demos().size(), 1u);
  const DemoEpisode late = c.Read(c.demos()[0]);
  EXPECT_GE(late.init_index, 2);
  bool matched = false;
  for (const auto& name : a.demos()) {
    const DemoEpisode x = a.Read(name);
    if (x.init_index != late.init_index) continue;
    EXPECT_TRUE(x == late);
    matched = true;
  }
  EXPECT_EQ(matched, late.init_index < full.attempts) << late.init_index;
  o.first_init = -1;
  EXPECT_THROW(GenerateDemos({&task}, o), std::exception);
  fs::remove_all(base);
}

}  // namespace
}  // namespace foresight::sim
