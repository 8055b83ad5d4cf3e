#include "core/data_path.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace core {
namespace {

// sets an environment variable for one test and restores it after
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had_) setenv(name_, old_.c_str(), 1);
    else unsetenv(name_);
  }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

TEST(DataPathTest, FindsTheSourceTreeLast) {
  const auto dirs = DataDirs();
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_EQ(dirs.back(), KICKLAB_SOURCE_DIR);
  EXPECT_TRUE(std::filesystem::exists(DataPath("robot_models/nao_type4.urdf")));
}

TEST(DataPathTest, TheEnvironmentComesFirstWhenItHoldsTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("kicklab_data_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "robot_models" / "skills");
  std::ofstream(dir / "robot_models" / "skills" / "ut.skl") << "# a copy\n";
  const ScopedEnv env("KICKLAB_DATA_DIR", dir.string());
  EXPECT_EQ(DataDirs().front(), dir.string());
  EXPECT_EQ(DataPath("robot_models/skills/ut.skl"), dir.string() + "/robot_models/skills/ut.skl");
  // not there: the next dir that has it (here the source tree)
  EXPECT_EQ(DataPath("robot_models/nao_type4.urdf"),
            std::string(KICKLAB_SOURCE_DIR) + "/robot_models/nao_type4.urdf");
  // nowhere: the environment's path, so the error names where one would look
  EXPECT_EQ(DataPath("robot_models/none.urdf"), dir.string() + "/robot_models/none.urdf");
  std::filesystem::remove_all(dir);
}

TEST(DataPathTest, AnEmptyEnvironmentVariableIsIgnored) {
  const ScopedEnv env("KICKLAB_DATA_DIR", "");
  EXPECT_EQ(DataPath("robot_models/none.urdf"), std::string(KICKLAB_SOURCE_DIR) + "/robot_models/none.urdf");
}

TEST(DataPathTest, LooksBesideTheBinary) {
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  bool found = false;
  for (const auto& d : DataDirs()) found = found || d == exe + "/kicklab_data";
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace core
