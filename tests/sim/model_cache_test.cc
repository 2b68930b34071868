// The compiled-model cache (mujoco_adapter/model_cache.h): a scene is compiled once per
// process and every World gets its own copy, equal to a fresh compilation;
// a change to one world's model (as an injected error makes) reaches no
// other; a different file's bytes or other objects are another model.

#include "mujoco_adapter/model_cache.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "sim/world.h"

namespace testbed::sim {
namespace {

World::Options PandaOptions() {
  World::Options options;
  options.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/panda.xml";
  return options;
}

TEST(ModelCacheTest, EveryWorldGetsItsOwnCopyOfOneCompilation) {
  const World first(PandaOptions());
  const ModelCacheStats before = ModelCacheStatistics();
  World second(PandaOptions());
  const ModelCacheStats after = ModelCacheStatistics();
  EXPECT_EQ(after.compiles, before.compiles);  // copied, not compiled again
  EXPECT_EQ(after.copies, before.copies + 1);
  // The copy is the model a fresh compilation gives.
  const MjModelPtr fresh = LoadModel(PandaOptions().mjcf_path);
  ASSERT_EQ(second.model()->nbody, fresh->nbody);
  for (int i = 0; i < 3 * fresh->nbody; ++i) {
    EXPECT_EQ(second.model()->body_pos[i], fresh->body_pos[i]) << i;
  }
  // A change to one world's model stays there.
  second.mutable_model()->body_pos[3 * 2] += 0.01;
  const World third(PandaOptions());
  EXPECT_EQ(third.model()->body_pos[3 * 2], fresh->body_pos[3 * 2]);
  EXPECT_EQ(first.model()->body_pos[3 * 2], fresh->body_pos[3 * 2]);
}

TEST(ModelCacheTest, OtherBytesOrObjectsAreAnotherModel) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("testbed_model_cache_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "scene.xml").string();
  const auto write = [&](double x) {
    std::ofstream(file) << "<mujoco><worldbody><body name=\"b\" pos=\"" << x
                        << " 0 0\"><freejoint/><geom size=\"0.1\"/></body></worldbody></mujoco>";
  };
  World::Options options;
  options.mjcf_path = file;
  write(0.5);
  const World a(options);
  write(0.75);  // the same path, other bytes
  const World b(options);
  EXPECT_EQ(a.model()->body_pos[3], 0.5);
  EXPECT_EQ(b.model()->body_pos[3], 0.75);
  WorldObject box;
  box.name = "box";
  box.shape = ObjectShape::kBox;
  box.size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  box.position_m = Eigen::Vector3d(2, 0, 0);
  options.objects = {box};
  const World c(options);
  EXPECT_EQ(c.model()->ngeom, b.model()->ngeom + 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace testbed::sim
