#pragma once
// One versioned file format for every learned artefact (phase-1 result, policy, evaluation report,
// checkpoint): a JSON document with a fixed header and a kind-specific payload, read strictly.
// A policy's Q-table lives in a binary sidecar beside the JSON. Layout and rules: docs/table-format.md.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "learning/q_table.h"

namespace learning {

inline constexpr std::string_view kTableFormatName = "kicklab-table";
inline constexpr int kTableFormatVersion = 1;  // the only version this program reads and writes
inline constexpr std::string_view kQTableMagic = "KQTAB001";

enum class TableKind { kPhase1, kPolicy, kReport, kCheckpoint };

std::string_view KindName(TableKind kind);  // "phase1", "policy", "report", "checkpoint"

// the program version compiled in (KICKLAB_VERSION)
std::string ProgramVersion();

struct TableHeader {
  TableKind kind = TableKind::kPhase1;
  // format_version and program_version are filled by the readers; writers always write
  // kTableFormatVersion and ProgramVersion()
  int format_version = kTableFormatVersion;
  std::string program_version;
  std::string command_line;     // how the producing tool was run
  std::uint64_t seed = 0;       // the seed of every random draw that made the table
  nlohmann::json config = nlohmann::json::object();  // the full config used (a JSON object)
  std::string physics_fingerprint;  // 16 lower-case hex digits (core::FingerprintBuilder::Hex)
};

struct Table {
  TableHeader header;
  nlohmann::json payload;  // a JSON object
};

struct QTableFile {
  TableHeader header;
  nlohmann::json payload;  // payload_extra as written (without the sidecar record)
  QTable table;
};

struct Checkpoint {
  TableHeader header;
  nlohmann::json payload;
  std::optional<QTable> table;
};

// Writes {"format", "kind", "format_version", "program_version", "created_by", "physics_fingerprint",
// "payload"} atomically, as deterministic JSON (sorted keys, 2-space indent). payload must be an object.
// Non-finite numbers in payload or config throw std::invalid_argument (JSON cannot hold them).
void WriteTable(const std::string& path, const TableHeader& header, const nlohmann::json& payload);

// Reads and checks the header strictly; throws core::InputError naming the file and the field
// for: missing file, malformed or truncated JSON (with the parse position), duplicate keys, wrong
// "format", unsupported format_version, wrong kind, missing, unknown or mistyped header fields.
// The physics fingerprint is returned, not compared (regress loads tables made with other physics).
Table ReadTable(const std::string& path, TableKind expected_kind);
// the kind of the table file at path, after the same format and version checks as ReadTable
TableKind PeekTableKind(const std::string& path);

// Throws InputError if the table was made with other physics than expected_fingerprint.
void RequireFingerprint(const std::string& path, const TableHeader& header,
                        std::string_view expected_fingerprint);

// Policy (kind "policy"): writes the Q-table sidecar "<stem>.<checksum>.qtab" beside json_path first,
// then the JSON, each atomically, so the JSON on disk always names a complete sidecar; then removes
// the sidecar the previous JSON named. payload_extra must not hold "q_table".
void WriteQTableFile(const std::string& json_path, const TableHeader& header,
                     const nlohmann::json& payload_extra, const QTable& table);

// Reads a policy and its sidecar; checks the sidecar's size, magic, checksum and dimensions against
// the JSON, and the dimensions against the caller's grid ("table for another grid").
QTableFile ReadQTableFile(const std::string& json_path, int expected_states, int expected_actions);

// Checkpoint (kind "checkpoint"): an arbitrary payload and, if table is not null, a Q-table sidecar
// written as for a policy.
void WriteCheckpoint(const std::string& json_path, const TableHeader& header,
                     const nlohmann::json& payload, const QTable* table);
// expected_states/actions are checked when the checkpoint holds a table
Checkpoint ReadCheckpoint(const std::string& json_path, int expected_states, int expected_actions);

// Strict reader for one JSON object of a table file. Each getter marks its key as known and throws
// InputError "<file>: field <path>.<key>: <what was expected>, got <what was there>";
// RejectUnknownFields() then throws for any key no getter asked for. The json must outlive the reader.
class StrictObject {
 public:
  // path: dotted location of this object in the file ("payload", "payload.grid"); "" for the root
  StrictObject(const nlohmann::json& json, std::string file, std::string path);

  bool Has(std::string_view key);  // marks the key as known, present or not
  double Number(std::string_view key);  // a finite number; null (how NaN would appear) is rejected
  std::int64_t Integer(std::string_view key);  // an integer written without fraction or exponent
  std::int64_t Integer(std::string_view key, std::int64_t min, std::int64_t max);
  std::uint64_t Unsigned(std::string_view key);
  bool Bool(std::string_view key);
  std::string String(std::string_view key);
  std::vector<double> Numbers(std::string_view key);  // an array of finite numbers
  StrictObject Object(std::string_view key);
  std::vector<StrictObject> Objects(std::string_view key);  // an array of objects
  const nlohmann::json& Any(std::string_view key);  // present, any type

  void RejectUnknownFields() const;

  // for the caller's own checks: throws InputError "<file>: field <path>.<key>: <problem>"
  [[noreturn]] void Fail(std::string_view key, const std::string& problem) const;
  std::string FieldPath(std::string_view key) const;
  const std::string& File() const { return file_; }

 private:
  const nlohmann::json& Get(std::string_view key);
  const nlohmann::json* json_;
  std::string file_;
  std::string path_;
  std::set<std::string, std::less<>> known_;
};

}  // namespace learning
