#include "learning/table_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/fingerprint.h"
#include "core/error.h"

namespace learning {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using core::InputError;

// tricky doubles: each must come back with the same bits
const std::vector<double> kTricky = {0.1, -0.0, 1e-300, 4.9406564584124654e-324, 1.7976931348623157e308,
                                     -2.5, 1.0 / 3.0, 12345678.901234567};

TableHeader MakeHeader(TableKind kind) {
  TableHeader h;
  h.kind = kind;
  h.command_line = "kicklab train --seed 7 --config cfg.json";
  h.seed = 18446744073709551615ull;  // uint64 max survives JSON
  h.config = {{"episodes", 1000}, {"alpha", 0.1}, {"grid", {{"rows", 34}, {"cols", 53}}}};
  h.physics_fingerprint = "0123456789abcdef";
  return h;
}

QTable SmallTable() {
  QTable t(3, 4, 0.0);
  for (int s = 0; s < 3; ++s) {
    for (int a = 0; a < 4; ++a) {
      t.SetValue(s, a, kTricky[static_cast<std::size_t>(s * 4 + a) % kTricky.size()] + (s == 2 ? a : 0));
      t.SetVisits(s, a, static_cast<std::uint32_t>(s * 1000 + a * 7 + (s == 1 && a == 3 ? 4000000000u : 0)));
    }
  }
  return t;
}

void ExpectSameTable(const QTable& a, const QTable& b) {
  ASSERT_EQ(a.NumStates(), b.NumStates());
  ASSERT_EQ(a.NumActions(), b.NumActions());
  for (std::size_t i = 0; i < a.Values().size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.Values()[i]), std::bit_cast<std::uint64_t>(b.Values()[i])) << i;
    EXPECT_EQ(a.VisitCounts()[i], b.VisitCounts()[i]) << i;
  }
}

// the message holds every one of the given pieces
::testing::AssertionResult Says(const std::string& message, const std::vector<std::string>& pieces) {
  for (const std::string& piece : pieces) {
    if (message.find(piece) == std::string::npos) {
      return ::testing::AssertionFailure() << "\"" << message << "\" lacks \"" << piece << "\"";
    }
  }
  return ::testing::AssertionSuccess();
}

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError thrown)";
}

class TableFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("kicklab_tables_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // rewrite a JSON file after changing it
  template <typename F>
  void EditJson(const std::string& path, F&& edit) {
    json doc = json::parse(core::ReadFile(path));
    edit(doc);
    core::WriteFileAtomically(path, doc.dump(2));
  }

  std::string SidecarOf(const std::string& json_path) {
    return Path(json::parse(core::ReadFile(json_path))["payload"]["q_table"]["file"].get<std::string>());
  }

  // change sidecar bytes, then make its checksums consistent again, so only the change is wrong
  template <typename F>
  void PatchSidecarKeepingChecksums(const std::string& json_path, F&& patch) {
    const std::string sidecar = SidecarOf(json_path);
    std::string bytes = core::ReadFile(sidecar);
    patch(bytes);
    const std::uint64_t sum = core::Fnv1a64(std::string_view(bytes).substr(0, bytes.size() - 8));
    for (int i = 0; i < 8; ++i) bytes[bytes.size() - 8 + i] = static_cast<char>((sum >> (8 * i)) & 0xff);
    core::WriteFileAtomically(sidecar, bytes);
    EditJson(json_path, [&](json& doc) { doc["payload"]["q_table"]["checksum"] = core::HexU64(sum); });
  }

  std::vector<std::string> Sidecars() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path().extension() == ".qtab") names.push_back(e.path().filename().string());
    }
    return names;
  }

  fs::path dir_;
};

json TrickyPayload() {
  return {{"radius_m", 0.1}, {"values", kTricky}, {"name", "kick stand"}, {"nested", {{"n", -3}, {"ok", true}}}};
}

TEST_F(TableFileTest, EveryKindRoundTripsBitIdentically) {
  for (TableKind kind : {TableKind::kPhase1, TableKind::kPolicy, TableKind::kReport, TableKind::kCheckpoint}) {
    const std::string path = Path(std::string(KindName(kind)) + ".json");
    const TableHeader written = MakeHeader(kind);
    WriteTable(path, written, TrickyPayload());
    const Table read = ReadTable(path, kind);
    EXPECT_EQ(read.header.kind, kind);
    EXPECT_EQ(read.header.format_version, kTableFormatVersion);
    EXPECT_EQ(read.header.program_version, KICKLAB_VERSION);
    EXPECT_EQ(read.header.command_line, written.command_line);
    EXPECT_EQ(read.header.seed, written.seed);
    EXPECT_EQ(read.header.config, written.config);
    EXPECT_EQ(read.header.physics_fingerprint, written.physics_fingerprint);
    EXPECT_EQ(read.payload, TrickyPayload());
    // json == treats 0.0 and -0.0 alike; compare the bits
    const auto& values = read.payload["values"];
    for (std::size_t i = 0; i < kTricky.size(); ++i) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(values[i].get<double>()), std::bit_cast<std::uint64_t>(kTricky[i]));
    }
  }
}

TEST_F(TableFileTest, OutputIsDeterministicSortedJson) {
  WriteTable(Path("a.json"), MakeHeader(TableKind::kReport), TrickyPayload());
  WriteTable(Path("b.json"), MakeHeader(TableKind::kReport), TrickyPayload());
  const std::string text = core::ReadFile(Path("a.json"));
  EXPECT_EQ(text, core::ReadFile(Path("b.json")));
  EXPECT_EQ(text.back(), '\n');
  EXPECT_LT(text.find("\"created_by\""), text.find("\"format\""));
  EXPECT_LT(text.find("\"format\""), text.find("\"payload\""));
  EXPECT_NE(text.find("\n  \"kind\": \"report\""), std::string::npos);
}

TEST_F(TableFileTest, WriterRefusesNonFiniteNumbers) {
  json payload = TrickyPayload();
  payload["values"][2] = std::nan("");
  EXPECT_THROW(WriteTable(Path("t.json"), MakeHeader(TableKind::kPhase1), payload), std::invalid_argument);
  TableHeader header = MakeHeader(TableKind::kPhase1);
  header.config["alpha"] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(WriteTable(Path("t.json"), header, TrickyPayload()), std::invalid_argument);
  EXPECT_FALSE(fs::exists(Path("t.json")));
}

TEST_F(TableFileTest, MissingFileNamesPath) {
  const std::string path = Path("nope.json");
  EXPECT_TRUE(Says(ErrorOf([&] { ReadTable(path, TableKind::kPhase1); }), {path, "cannot read"}));
}

TEST_F(TableFileTest, TruncatedFileReportsParsePosition) {
  const std::string path = Path("t.json");
  WriteTable(path, MakeHeader(TableKind::kPhase1), TrickyPayload());
  const std::string text = core::ReadFile(path);
  core::WriteFileAtomically(path, text.substr(0, text.size() / 2));
  EXPECT_TRUE(Says(ErrorOf([&] { ReadTable(path, TableKind::kPhase1); }),
                   {path, "not valid JSON", "at byte", "line"}));
  core::WriteFileAtomically(path, "");
  EXPECT_TRUE(Says(ErrorOf([&] { ReadTable(path, TableKind::kPhase1); }), {path, "not valid JSON"}));
}

TEST_F(TableFileTest, HeaderErrorsNameFileAndField) {
  const std::string path = Path("t.json");
  struct Case {
    const char* what;
    std::function<void(json&)> edit;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases = {
      {"wrong format", [](json& d) { d["format"] = "other"; }, {"field format:", "not a kicklab table"}},
      {"newer version", [](json& d) { d["format_version"] = 2; },
       {"field format_version:", "version 2 is not supported", "reads version 1"}},
      {"version as text", [](json& d) { d["format_version"] = "1"; }, {"field format_version:", "expected an integer"}},
      {"wrong kind", [](json& d) { d["kind"] = "report"; }, {"field kind:", "expected a phase1 table, got a report"}},
      {"unknown kind", [](json& d) { d["kind"] = "qtable"; }, {"field kind:", "expected one of"}},
      {"unknown field", [](json& d) { d["extra"] = 1; }, {"field extra: unknown field"}},
      {"unknown nested field", [](json& d) { d["created_by"]["host"] = "x"; },
       {"field created_by.host: unknown field"}},
      {"missing field", [](json& d) { d.erase("physics_fingerprint"); }, {"field physics_fingerprint: missing"}},
      {"missing nested", [](json& d) { d["created_by"].erase("seed"); }, {"field created_by.seed: missing"}},
      {"seed wrong type", [](json& d) { d["created_by"]["seed"] = "7"; },
       {"field created_by.seed:", "expected a non-negative integer", "got string"}},
      {"negative seed", [](json& d) { d["created_by"]["seed"] = -1; }, {"field created_by.seed:"}},
      {"null seed", [](json& d) { d["created_by"]["seed"] = nullptr; }, {"field created_by.seed:", "got null"}},
      {"config not object", [](json& d) { d["created_by"]["config"] = json::array(); },
       {"field created_by.config: expected an object"}},
      {"bad fingerprint", [](json& d) { d["physics_fingerprint"] = "ABC"; }, {"field physics_fingerprint:", "hex"}},
      {"payload not object", [](json& d) { d["payload"] = 3; }, {"field payload: expected an object"}},
      {"root not object", [](json& d) { d = json::array({1, 2}); }, {"expected a JSON object at the top level"}},
  };
  for (const Case& c : cases) {
    WriteTable(path, MakeHeader(TableKind::kPhase1), TrickyPayload());
    EditJson(path, c.edit);
    std::vector<std::string> says = c.says;
    says.push_back(path);
    EXPECT_TRUE(Says(ErrorOf([&] { ReadTable(path, TableKind::kPhase1); }), says)) << c.what;
  }
}

TEST_F(TableFileTest, DuplicateKeysAreRejected) {
  const std::string path = Path("t.json");
  WriteTable(path, MakeHeader(TableKind::kPhase1), TrickyPayload());
  std::string text = core::ReadFile(path);
  text.replace(text.find("\"seed\""), 6, "\"seed\": 1, \"seed\"");
  core::WriteFileAtomically(path, text);
  EXPECT_TRUE(Says(ErrorOf([&] { ReadTable(path, TableKind::kPhase1); }), {path, "duplicate key \"seed\""}));
}

TEST_F(TableFileTest, StrictPayloadReadingNamesFieldPaths) {
  const std::string file = "/some/phase1.json";
  const json payload = {{"radius_m", nullptr},
                        {"offset_m", "0.1"},
                        {"count", 5.5},
                        {"xs", {1.0, 2.0, nullptr}},
                        {"blocks", {{{"r", 1}}, 2}},
                        {"ok", 0.25}};
  StrictObject p(payload, file, "payload");
  EXPECT_TRUE(Says(ErrorOf([&] { p.Number("radius_m"); }),
                   {file, "field payload.radius_m: expected a finite number, got null"}));
  EXPECT_TRUE(Says(ErrorOf([&] { p.Number("offset_m"); }), {"field payload.offset_m:", "got string \"0.1\""}));
  EXPECT_TRUE(Says(ErrorOf([&] { p.Integer("count"); }), {"field payload.count: expected an integer"}));
  EXPECT_TRUE(Says(ErrorOf([&] { p.Numbers("xs"); }), {"field payload.xs[2]: expected a finite number, got null"}));
  EXPECT_TRUE(Says(ErrorOf([&] { p.Number("missing_m"); }), {"field payload.missing_m: missing"}));
  EXPECT_TRUE(Says(ErrorOf([&] { p.Objects("blocks"); }), {"field payload.blocks[1]: expected an object"}));
  EXPECT_DOUBLE_EQ(p.Number("ok"), 0.25);
}

TEST_F(TableFileTest, StrictObjectRangesAndUnknownFields) {
  const std::string file = "/some/phase1.json";
  const json payload = {{"grid", {{"rows", 0}, {"extra", 1}}}, {"flag", true}, {"later", 1}};
  StrictObject p(payload, file, "payload");
  StrictObject grid = p.Object("grid");
  EXPECT_TRUE(Says(ErrorOf([&] { grid.Integer("rows", 1, 100); }),
                   {file, "field payload.grid.rows: expected an integer in [1, 100], got 0"}));
  EXPECT_TRUE(Says(ErrorOf([&] { grid.RejectUnknownFields(); }), {"field payload.grid.extra: unknown field"}));
  EXPECT_TRUE(p.Bool("flag"));
  EXPECT_TRUE(Says(ErrorOf([&] { p.RejectUnknownFields(); }), {"field payload.later: unknown field"}));
  EXPECT_TRUE(p.Has("later"));
  EXPECT_FALSE(p.Has("absent"));
  EXPECT_EQ(ErrorOf([&] { p.RejectUnknownFields(); }), "(no InputError thrown)");
}

TEST_F(TableFileTest, QTableRoundTripsWithSidecar) {
  const std::string path = Path("policy.json");
  const QTable table = SmallTable();
  const json extra = {{"episodes", 500}, {"greedy", {1, 2, 3}}};
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), extra, table);
  const QTableFile read = ReadQTableFile(path, 3, 4);
  ExpectSameTable(read.table, table);
  EXPECT_EQ(read.payload, extra);
  EXPECT_EQ(read.header.physics_fingerprint, "0123456789abcdef");

  const json record = json::parse(core::ReadFile(path))["payload"]["q_table"];
  const std::string name = record["file"];
  EXPECT_EQ(name, "policy." + record["checksum"].get<std::string>() + ".qtab");
  EXPECT_EQ(record["bytes"], 16 + 12 * 12 + 8);
  EXPECT_EQ(record["num_states"], 3);
  EXPECT_EQ(record["num_actions"], 4);
  EXPECT_EQ(Sidecars(), std::vector<std::string>{name});
}

TEST_F(TableFileTest, SidecarLayoutIsAsDocumented) {
  const std::string path = Path("policy.json");
  const QTable table = SmallTable();
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), table);
  const std::string b = core::ReadFile(SidecarOf(path));
  ASSERT_EQ(b.size(), 168u);
  auto u = [&](std::size_t at, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t{static_cast<unsigned char>(b[at + i])} << (8 * i);
    return v;
  };
  EXPECT_EQ(b.substr(0, 8), "KQTAB001");
  EXPECT_EQ(u(8, 4), 3u);
  EXPECT_EQ(u(12, 4), 4u);
  EXPECT_EQ(u(16, 8), std::bit_cast<std::uint64_t>(table.Value(0, 0)));
  EXPECT_EQ(u(16 + 8 * 6, 8), std::bit_cast<std::uint64_t>(table.Value(1, 2)));  // state-major
  EXPECT_EQ(u(16 + 96 + 4 * 7, 4), table.Visits(1, 3));
  EXPECT_EQ(u(160, 8), core::Fnv1a64(std::string_view(b).substr(0, 160)));
}

TEST_F(TableFileTest, RewriteReplacesSidecarAndKeepsJsonConsistent) {
  const std::string path = Path("policy.json");
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  const std::string first = SidecarOf(path);
  QTable changed = SmallTable();
  changed.SetValue(0, 0, 42.0);
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), changed);
  EXPECT_NE(SidecarOf(path), first);
  EXPECT_FALSE(fs::exists(first));
  EXPECT_EQ(Sidecars().size(), 1u);
  EXPECT_EQ(ReadQTableFile(path, 3, 4).table.Value(0, 0), 42.0);
  // an identical rewrite keeps the same name and still reads
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), changed);
  EXPECT_EQ(Sidecars().size(), 1u);
  EXPECT_EQ(ReadQTableFile(path, 3, 4).table.Value(0, 0), 42.0);
}

TEST_F(TableFileTest, TableForAnotherGridIsRejected) {
  const std::string path = Path("policy.json");
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 1802, 361); }),
                   {path, "table for another grid", "3 states x 4 actions", "1802 x 361"}));
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 5); }), {"table for another grid"}));
}

TEST_F(TableFileTest, SidecarChecksumMismatchIsRejected) {
  const std::string path = Path("policy.json");
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  const std::string sidecar = SidecarOf(path);
  std::string bytes = core::ReadFile(sidecar);
  bytes[40] ^= 0x01;  // one bit of a Q value
  core::WriteFileAtomically(sidecar, bytes);
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }), {sidecar, "checksum mismatch", "corrupt"}));
}

TEST_F(TableFileTest, SidecarFromAnotherWriteIsRejected) {
  const std::string path = Path("policy.json");
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  EditJson(path, [](json& d) { d["payload"]["q_table"]["checksum"] = "00000000deadbeef"; });
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }),
                   {path, "checksum mismatch", "payload.q_table.checksum", "another write"}));
}

TEST_F(TableFileTest, MissingOrTruncatedSidecarIsRejected) {
  const std::string path = Path("policy.json");
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  const std::string sidecar = SidecarOf(path);
  const std::string bytes = core::ReadFile(sidecar);
  core::WriteFileAtomically(sidecar, bytes.substr(0, bytes.size() / 2));
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }), {sidecar, "84 bytes", "records 168", "truncated"}));
  fs::remove(sidecar);
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }),
                   {path, "field payload.q_table.file", "sidecar missing", sidecar}));
}

TEST_F(TableFileTest, SidecarContentsAreCheckedAgainstJson) {
  const std::string path = Path("policy.json");
  // dims swapped in the JSON: same byte count, so only the sidecar's own header can tell
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  EditJson(path, [](json& d) {
    d["payload"]["q_table"]["num_states"] = 4;
    d["payload"]["q_table"]["num_actions"] = 3;
  });
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 4, 3); }), {"sidecar holds 3 x 4", "records 4 x 3"}));

  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  EditJson(path, [](json& d) { d["payload"]["q_table"]["bytes"] = 100; });
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }), {path, "field payload.q_table.bytes", "expected 168"}));

  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  EditJson(path, [](json& d) { d["payload"]["q_table"]["file"] = "../elsewhere.qtab"; });
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }), {"field payload.q_table.file", "beside the JSON"}));

  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  EditJson(path, [](json& d) { d["payload"]["q_table"]["extra"] = 1; });
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }), {"field payload.q_table.extra: unknown field"}));

  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  EditJson(path, [](json& d) { d["payload"].erase("q_table"); });
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }), {path, "field payload.q_table: missing"}));
}

TEST_F(TableFileTest, CorruptButConsistentSidecarIsRejected) {
  const std::string path = Path("policy.json");
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  // a NaN Q value with valid checksums: NaN never reaches a table
  PatchSidecarKeepingChecksums(path, [](std::string& b) {
    const std::uint64_t nan = std::bit_cast<std::uint64_t>(std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < 8; ++i) b[16 + 8 * 5 + i] = static_cast<char>((nan >> (8 * i)) & 0xff);
  });
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }), {"state 1, action 1 is not finite"}));

  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), SmallTable());
  PatchSidecarKeepingChecksums(path, [](std::string& b) { b[7] = '2'; });
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }), {"not a Q-table sidecar"}));
}

TEST_F(TableFileTest, QTableWriterRefusesBadInput) {
  const std::string path = Path("policy.json");
  EXPECT_THROW(WriteQTableFile(path, MakeHeader(TableKind::kPhase1), json::object(), SmallTable()),
               std::invalid_argument);
  EXPECT_THROW(WriteQTableFile(path, MakeHeader(TableKind::kPolicy), {{"q_table", 1}}, SmallTable()),
               std::invalid_argument);
  QTable bad = SmallTable();
  bad.SetValue(2, 3, std::numeric_limits<double>::infinity());
  EXPECT_THROW(WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), bad), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(Sidecars().empty());
  // a phase-1 table is not a policy
  WriteTable(Path("phase1.json"), MakeHeader(TableKind::kPhase1), json::object());
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(Path("phase1.json"), 3, 4); }),
                   {"field kind: expected a policy table, got a phase1 table"}));
}

TEST_F(TableFileTest, CheckpointsRoundTripWithAndWithoutTable) {
  const std::string path = Path("run.ckpt.json");
  const json state = {{"episode", 1234}, {"epsilon", 0.05}, {"rng", {{"state", 99}}}};
  const QTable table = SmallTable();
  WriteCheckpoint(path, MakeHeader(TableKind::kCheckpoint), state, &table);
  EXPECT_EQ(SidecarOf(path).find(Path("run.ckpt.")), 0u);
  Checkpoint read = ReadCheckpoint(path, 3, 4);
  EXPECT_EQ(read.payload, state);
  ASSERT_TRUE(read.table.has_value());
  ExpectSameTable(*read.table, table);
  EXPECT_TRUE(Says(ErrorOf([&] { ReadCheckpoint(path, 2, 4); }), {"table for another grid"}));

  // overwriting with a table-less checkpoint removes the old sidecar
  WriteCheckpoint(path, MakeHeader(TableKind::kCheckpoint), state, nullptr);
  read = ReadCheckpoint(path, 3, 4);
  EXPECT_EQ(read.payload, state);
  EXPECT_FALSE(read.table.has_value());
  EXPECT_TRUE(Sidecars().empty());
  EXPECT_THROW(WriteCheckpoint(path, MakeHeader(TableKind::kPolicy), state, nullptr), std::invalid_argument);
}

TEST_F(TableFileTest, FingerprintMismatchIsReportedOnRequest) {
  const std::string path = Path("t.json");
  WriteTable(path, MakeHeader(TableKind::kPhase1), json::object());
  const Table t = ReadTable(path, TableKind::kPhase1);  // loads whatever the physics
  EXPECT_NO_THROW(RequireFingerprint(path, t.header, "0123456789abcdef"));
  EXPECT_TRUE(Says(ErrorOf([&] { RequireFingerprint(path, t.header, "fedcba9876543210"); }),
                   {path, "field physics_fingerprint", "0123456789abcdef", "fedcba9876543210"}));
}

TEST_F(TableFileTest, FullSizeGridRoundTrip) {
  // the paper-sized grid: 1802 states x 361 kick angles
  QTable table(1802, 361, 0.0);
  for (int s = 0; s < 1802; ++s) {
    for (int a = 0; a < 361; ++a) {
      table.SetValue(s, a, std::sin(0.001 * (s * 361 + a)) * 100.0);
      table.SetVisits(s, a, static_cast<std::uint32_t>((s * 31 + a) % 977));
    }
  }
  const std::string path = Path("policy.json");
  const auto t0 = std::chrono::steady_clock::now();
  WriteQTableFile(path, MakeHeader(TableKind::kPolicy), json::object(), table);
  const auto t1 = std::chrono::steady_clock::now();
  const QTableFile read = ReadQTableFile(path, 1802, 361);
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_EQ(fs::file_size(SidecarOf(path)), 16u + 12u * 1802u * 361u + 8u);
  EXPECT_EQ(read.table.Values(), table.Values());
  EXPECT_EQ(read.table.VisitCounts(), table.VisitCounts());
  std::cout << "[ info ] 1802x361 sidecar " << fs::file_size(SidecarOf(path)) << " bytes, write "
            << std::chrono::duration<double, std::milli>(t1 - t0).count() << " ms, read "
            << std::chrono::duration<double, std::milli>(t2 - t1).count() << " ms\n";
}

}  // namespace
}  // namespace learning

namespace learning {
namespace {

// issue 14: 150,000 levels of nesting (300 KB) overflowed the stack in every table reader
// (nlohmann copies and prints recursively); now refused at depth 64, in every kind and in a policy
TEST_F(TableFileTest, DeeplyNestedJsonIsRefusedNotAStackOverflow) {
  const std::string path = Path("deep.json");
  WriteTable(path, MakeHeader(TableKind::kPhase1), TrickyPayload());
  std::string text = core::ReadFile(path);
  const std::string deep = std::string(150000, '[') + std::string(150000, ']');
  text.replace(text.find("\"kick stand\""), 12, deep);
  core::WriteFileAtomically(path, text);
  for (TableKind kind : {TableKind::kPhase1, TableKind::kReport}) {
    EXPECT_TRUE(Says(ErrorOf([&] { ReadTable(path, kind); }), {path, "nested deeper than 64 levels"}));
  }
  EXPECT_TRUE(Says(ErrorOf([&] { PeekTableKind(path); }), {path, "nested deeper than 64 levels"}));
  EXPECT_TRUE(Says(ErrorOf([&] { ReadQTableFile(path, 3, 4); }), {path, "nested deeper than 64 levels"}));
  EXPECT_TRUE(Says(ErrorOf([&] { ReadCheckpoint(path, 3, 4); }), {path, "nested deeper than 64 levels"}));
  // objects count too; 60 levels (a deep but legal payload) still read
  text = core::ReadFile(path);
  std::string objects;
  for (int i = 0; i < 100; ++i) objects += "{\"a\":";
  objects += "1" + std::string(100, '}');
  text.replace(text.find(deep), deep.size(), objects);
  core::WriteFileAtomically(path, text);
  EXPECT_TRUE(Says(ErrorOf([&] { ReadTable(path, TableKind::kPhase1); }), {"nested deeper than 64 levels"}));
  json legal = 1;
  for (int i = 0; i < 60; ++i) legal = json::array({legal});
  WriteTable(path, MakeHeader(TableKind::kPhase1), {{"deep", legal}});
  EXPECT_EQ(ReadTable(path, TableKind::kPhase1).payload["deep"], legal);
  EXPECT_EQ(PeekTableKind(path), TableKind::kPhase1);
}

}  // namespace
}  // namespace learning
