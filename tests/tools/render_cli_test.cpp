// `kicklab render kick|policy|phase1`, run as a user would: the binary, a temp folder, exit codes
// and the PNG files it leaves behind.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "render/image.h"
#include "tests/tools/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;

using Result = kicklab_test::CliResult;
using kicklab_test::Slurp;

class RenderCli : public kicklab_test::CliTest {};

uint32_t BigEndian32(const std::string& b, size_t at) {
  return (uint32_t(uint8_t(b[at])) << 24) | (uint32_t(uint8_t(b[at + 1])) << 16) |
         (uint32_t(uint8_t(b[at + 2])) << 8) | uint32_t(uint8_t(b[at + 3]));
}

// the PNG signature, then IHDR as the first chunk with the expected size
void ExpectPng(const std::string& path, int w, int h) {
  SCOPED_TRACE(path);
  ASSERT_TRUE(fs::exists(path));
  const std::string b = Slurp(path);
  ASSERT_GT(b.size(), 33u);
  EXPECT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(b.substr(12, 4), "IHDR");
  EXPECT_EQ(BigEndian32(b, 16), static_cast<uint32_t>(w));
  EXPECT_EQ(BigEndian32(b, 20), static_cast<uint32_t>(h));
  EXPECT_EQ(b.substr(b.size() - 8, 4), "IEND");
  // a real picture: clearly larger than a flat fill of the same size
  const size_t flat = render::EncodePng(render::Image(w, h, Eigen::Vector4f(0.2f, 0.5f, 0.2f, 1))).size();
  EXPECT_GT(b.size(), flat * 3 / 2);
}

// nothing but the given files in the folder (no temporaries left behind)
void ExpectOnlyFiles(const fs::path& dir, std::vector<std::string> names) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir)) found.push_back(e.path().filename().string());
  std::sort(found.begin(), found.end());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(found, names);
}

TEST_F(RenderCli, KickWritesStillFramesAndSummary) {
  const Result r = Kicklab("render kick --frames 3 --out " + P("kick.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  ExpectPng(P("kick.png"), 640, 480);
  for (int i = 0; i < 3; ++i) ExpectPng(P("kick_000" + std::to_string(i) + ".png"), 640, 480);
  ExpectOnlyFiles(dir_, {"kick.png", "kick_0000.png", "kick_0001.png", "kick_0002.png"});
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("out"), P("kick.png"));
  EXPECT_EQ(j.at("frames"), 3);
  EXPECT_EQ(j.at("terminal"), "rest");
  // the UT base kick from its default stand travels metres, close to straight
  EXPECT_GT(j.at("kick_range_m").get<double>(), 1.0);
  EXPECT_LT(std::abs(j.at("kick_offset_m").get<double>()), 0.5 * j.at("kick_range_m").get<double>());
  // frames differ from each other (the ball moves)
  EXPECT_NE(Slurp(P("kick_0000.png")), Slurp(P("kick_0002.png")));
}

TEST_F(RenderCli, KickSizeCameraAndGoalie) {
  const Result r = Kicklab("render kick --camera top --goalie standing --ball 12,1 --angle -0.1 --width 320 "
                           "--height 200 --out " + P("top.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  ExpectPng(P("top.png"), 320, 200);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("frames"), 0);
  ExpectOnlyFiles(dir_, {"top.png"});
}

TEST_F(RenderCli, KickRejectsBadInputWithoutWriting) {
  Result r = Kicklab("render kick --camera fisheye --out " + P("kick.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--camera"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("side"), std::string::npos) << r.err;
  r = Kicklab("render kick --out " + P("no_such_folder/kick.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no_such_folder"), std::string::npos) << r.err;
  r = Kicklab("render kick --ball 1 --out " + P("kick.png"));
  EXPECT_EQ(r.status, 2);
  r = Kicklab("render kick --goalie keeper --out " + P("kick.png"));
  EXPECT_EQ(r.status, 2);
  r = Kicklab("render kick --out " + P("kick.jpg"));
  EXPECT_EQ(r.status, 2);
  r = Kicklab("render kick");  // --out is required
  EXPECT_EQ(r.status, 2);
  ExpectOnlyFiles(dir_, {});
}

const char* kTraceHeader =
    "iteration,temperature,radius,offset,fitness,accepted,current_radius,current_offset,current_fitness,"
    "best_radius,best_offset,best_fitness\n";

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST_F(RenderCli, Phase1MapFromTrace) {
  WriteText(P("trace.csv"), std::string(kTraceHeader) +
                                "0,50,0.2,0.08,300,1,0.2,0.08,300,0.2,0.08,300\n"
                                "1,40,0.25,0.07,320,1,0.25,0.07,320,0.25,0.07,320\n"
                                "2,30,0.12,0.1,100,0,0.25,0.07,320,0.25,0.07,320\n"
                                "3,20,0.22,0.06,nan,0,0.25,0.07,320,0.25,0.07,320\n"
                                "4,10,0.27,0.09,310,1,0.27,0.09,310,0.25,0.07,320\n");
  const Result r = Kicklab("render phase1 --trace " + P("trace.csv") + " --width 400 --height 300 --out " +
                           P("phase1.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  ExpectPng(P("phase1.png"), 400, 300);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("rows"), 5);
  EXPECT_EQ(j.at("skipped_non_finite"), 1);
  EXPECT_DOUBLE_EQ(j.at("best_fitness").get<double>(), 320);
}

TEST_F(RenderCli, Phase1RejectsMalformedTraces) {
  WriteText(P("short.csv"), std::string(kTraceHeader) + "0,50,0.2,0.08,300,1,0.2,0.08,300,0.2,0.08,300\n"
                                                        "1,40,0.25,0.07,320,1,0.25\n");
  Result r = Kicklab("render phase1 --trace " + P("short.csv") + " --out " + P("a.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("short.csv:3"), std::string::npos) << r.err;

  WriteText(P("word.csv"), std::string(kTraceHeader) + "0,50,0.2,abc,300,1,0.2,0.08,300,0.2,0.08,300\n");
  r = Kicklab("render phase1 --trace " + P("word.csv") + " --out " + P("a.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("word.csv:2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("offset"), std::string::npos) << r.err;

  WriteText(P("flag.csv"), std::string(kTraceHeader) + "0,50,0.2,0.08,300,yes,0.2,0.08,300,0.2,0.08,300\n");
  r = Kicklab("render phase1 --trace " + P("flag.csv") + " --out " + P("a.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("flag.csv:2"), std::string::npos) << r.err;

  WriteText(P("header.csv"), "iteration,temp,radius\n0,1,0.2\n");
  r = Kicklab("render phase1 --trace " + P("header.csv") + " --out " + P("a.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("header.csv:1"), std::string::npos) << r.err;

  WriteText(P("empty.csv"), kTraceHeader);
  r = Kicklab("render phase1 --trace " + P("empty.csv") + " --out " + P("a.png"));
  EXPECT_EQ(r.status, 2);

  r = Kicklab("render phase1 --trace " + P("missing.csv") + " --out " + P("a.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(P("a.png")));
}

TEST_F(RenderCli, PolicyMapFromPhase2Policy) {
  Result r = Kicklab("phase1 --iterations 1 --kicks 1 --final-kicks 1 --jobs 1 --quiet --out " +
                     P("kick_stand.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  r = Kicklab("phase2 --stand " + P("kick_stand.json") + " --blocks 12,0 --episodes 2 --batch 2 "
              "--goalie standing --jobs 1 --quiet --out " + P("policy.json"));
  ASSERT_EQ(r.status, 0) << r.err;

  r = Kicklab("render policy --policy " + P("policy.json") + " --out " + P("policy.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  ExpectPng(P("policy.png"), 640, 480);
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("goalie"), "standing");
  EXPECT_GE(j.at("learned_blocks").get<int>(), 1);

  r = Kicklab("render policy --policy " + P("policy.json") + " --goalie diving --width 320 --height 240 --out " +
              P("policy_diving.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  ExpectPng(P("policy_diving.png"), 320, 240);
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("goalie"), "diving");

  r = Kicklab("render policy --policy " + P("policy.json") + " --goalie keeper --out " + P("bad.png"));
  EXPECT_EQ(r.status, 2);
  r = Kicklab("render policy --policy " + P("kick_stand.json") + " --out " + P("bad.png"));  // wrong kind
  EXPECT_EQ(r.status, 2);
  r = Kicklab("render policy --policy " + P("policy.json") + " --width 100 --height 80 --out " + P("bad.png"));
  EXPECT_EQ(r.status, 2);  // too small for the chart
  EXPECT_FALSE(fs::exists(P("bad.png")));
}

}  // namespace
