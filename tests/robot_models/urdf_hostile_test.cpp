// Hostile URDFs (issue 14): text urdfdom 3.0.1 would use as a printf format, numbers urdfdom would
// drop the element for, unphysical values, NaN mesh vertices, and a long chain listed in reverse
// order. Each must be an InputError naming the file, line, element, value and what was expected,
// or (the chain) load in linear time.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "robot_models/robot_model.h"
#include "robot_models/urdf_values.h"

namespace robot_models {

using core::InputError;
namespace {

namespace fs = std::filesystem;

std::string Data(const std::string& name) { return std::string(KICKLAB_TEST_DATA) + "/urdf/" + name; }

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class HostileUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kicklab_urdf_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "meshes");
    fs::copy_file(Data("meshes/tetra.obj"), dir_ / "meshes/tetra.obj");
    base_ = Slurp(Data("two_link.urdf"));
  }
  void TearDown() override { fs::remove_all(dir_); }

  // two_link.urdf with the first `from` replaced by `to`
  std::string Write(const std::string& from, const std::string& to, const std::string& name = "robot.urdf") {
    std::string text = base_;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // loading must fail with every one of `expect` in the message (and the file name)
  void ExpectRefused(const std::string& path, const std::vector<std::string>& expect) {
    try {
      LoadRobotModel(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      for (const std::string& s : expect) EXPECT_NE(msg.find(s), std::string::npos) << s << " in: " << msg;
    }
  }

  fs::path dir_;
  std::string base_;
};

TEST_F(HostileUrdf, ValidFileStillLoads) { EXPECT_EQ(LoadRobotModel(Write("", "")).bodies.size(), 2u); }

// urdfdom 3.0.1 logs "Unable to parse component [%n] ..." with the text as the format: an abort,
// a SIGSEGV, or stack words printed
TEST_F(HostileUrdf, PrintfDirectivesAreRefusedBeforeUrdfdom) {
  for (const std::string bad : {"0 0 %n", "%s%s", "%08x.%08x"}) {
    SCOPED_TRACE(bad);
    ExpectRefused(Write("rpy=\"0 0 1.5707963267948966\"", "rpy=\"" + bad + "\""),
                  {":26:", "joint 'hinge'", "<origin>", "'rpy'", "'%'"});
  }
  ExpectRefused(Write("name=\"hinge\"", "name=\"hinge%n\""), {"'%'", "attribute 'name'"});
}

// urdfdom drops an element whose number does not parse and returns the model without it
TEST_F(HostileUrdf, NanInAnElementUrdfdomWouldDropIsRefused) {
  ExpectRefused(Write("box size=\"0.1 0.2 0.3\"", "box size=\"nan 0.2 0.3\""),
                {":20:", "link 'base'", "<box>", "'size'", "'nan 0.2 0.3'", "3 positive numbers"});
  ExpectRefused(Write("<origin xyz=\"0 0 0.05\" rpy=\"0 0 0\"/>\n      <geometry><box",
                      "<origin xyz=\"0 nan 0.05\" rpy=\"0 0 0\"/>\n      <geometry><box"),
                {"link 'base'", "<origin>", "'xyz'", "'0 nan 0.05'"});
  ExpectRefused(Write("scale=\"0.1 0.2 0.3\"", "scale=\"0.1 nan 0.3\""), {"<mesh>", "'scale'", "nan"});
  ExpectRefused(Write("scale=\"0.1 0.2 0.3\"", "scale=\"0.1 0.2\""), {"<mesh>", "3 positive numbers"});
  ExpectRefused(Write("radius=\"0.01\" length=\"0.05\"", "radius=\"0.01\" length=\"inf\""), {"<cylinder>", "'length'"});
}

TEST_F(HostileUrdf, MessagesBlameTheRightElement) {
  // was "mass 0": urdfdom had failed to parse "nan" and left the default
  ExpectRefused(Write("<mass value=\"2\"/>", "<mass value=\"nan\"/>"),
                {"link 'base'", "<mass>", "'value'", "'nan'", "positive number"});
  // was blamed on the mass
  ExpectRefused(Write("<origin xyz=\"0 0 0.05\" rpy=\"0 0 0\"/>\n      <mass",
                      "<origin xyz=\"0 0 nan\" rpy=\"0 0 0\"/>\n      <mass"),
                {":9:", "link 'base'", "<origin>", "'xyz'"});
}

TEST_F(HostileUrdf, UnphysicalValuesAreRefusedWithTheBound) {
  ExpectRefused(Write("<mass value=\"2\"/>", "<mass value=\"1e308\"/>"), {"'1e308'", "at most 1000 kg"});
  ExpectRefused(Write("ixx=\"0.01\"", "ixx=\"1e300\""), {"<inertia>", "'ixx'", "[-1000, 1000]"});
  ExpectRefused(Write("box size=\"0.1 0.2 0.3\"", "box size=\"0.1 0.2 1e9\""), {"<box>", "at most 10 m"});
  ExpectRefused(Write("velocity=\"4\"", "velocity=\"1e300\""), {"<limit>", "'velocity'", "at most 100 rad/s"});
  ExpectRefused(Write("upper=\"1.0\"", "upper=\"7\""), {"<limit>", "'upper'", "3.14159265"});
  ExpectRefused(Write("xyz=\"0 0 0.5\"", "xyz=\"0 0 1e6\""), {"joint 'hinge'", "<origin>", "[-10, 10] m"});
  ExpectRefused(Write("rgba=\"1 0 0 1\"", "rgba=\"1 0 0 1e9\""), {"<color>", "'rgba'"});
}

TEST_F(HostileUrdf, NanMeshVerticesAreRefused) {
  std::ofstream(dir_ / "meshes/nan.obj") << "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n";
  ExpectRefused(Write("meshes/tetra.obj", "meshes/nan.obj"), {"nan.obj", "vertex", "finite"});
  std::ofstream(dir_ / "meshes/far.obj") << "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n";
  ExpectRefused(Write("meshes/tetra.obj", "meshes/far.obj"), {"far.obj", "vertex"});
}

// a chain of `n` links, listed leaf first; every link is 1 kg with a small diagonal inertia
std::string ReversedChain(int n) {
  std::ostringstream s;
  s << "<robot name=\"chain\">\n";
  for (int i = n - 1; i >= 0; --i) {
    s << "<link name=\"l" << i << "\"><inertial><mass value=\"1\"/>"
      << "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n";
    if (i > 0)
      s << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l" << i - 1 << "\"/><child link=\"l" << i
        << "\"/><origin xyz=\"0 0 0.001\"/><axis xyz=\"1 0 0\"/>"
        << "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  s << "</robot>\n";
  return s.str();
}

TEST_F(HostileUrdf, LongChainInReverseOrderLoadsFastAndTooLongIsRefused) {
  const std::string path = (dir_ / "chain.urdf").string();
  std::ofstream(path) << ReversedChain(kMaxUrdfLinks);
  const auto t0 = std::chrono::steady_clock::now();
  const RobotModel m = LoadRobotModel(path);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(m.bodies.size(), static_cast<std::size_t>(kMaxUrdfLinks));
  EXPECT_EQ(m.bodies[0].name, "l0");
  EXPECT_LT(s, 5.0) << "1000 links in reverse order took " << s << " s";  // ~0.1 s; quadratic took far longer

  std::ofstream(path) << ReversedChain(kMaxUrdfLinks + 1);
  ExpectRefused(path, {"<link>", "at most 1000 links"});
}

}  // namespace
}  // namespace robot_models
