#include "learning/table_file.h"

#include <unistd.h>

#include <bit>
#include <climits>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/fingerprint.h"
#include "core/error.h"

namespace learning {
namespace {

using nlohmann::json;
using core::InputError;

constexpr TableKind kAllKinds[] = {TableKind::kPhase1, TableKind::kPolicy, TableKind::kReport,
                                   TableKind::kCheckpoint};
constexpr std::size_t kSidecarHeaderBytes = 16;  // magic, uint32 num_states, uint32 num_actions
constexpr std::size_t kSidecarEntryBytes = 12;   // double value + uint32 visits
constexpr std::size_t kSidecarTrailerBytes = 8;  // uint64 FNV-1a 64 of everything before it
constexpr int kMaxTableDepth = 64;  // objects and arrays; kicklab's own tables nest at most 5

bool IsHex16(const std::string& s) {
  if (s.size() != 16) return false;
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

// a value shown in an error message, cut short
std::string Describe(const json& value) {
  if (value.is_null()) return "null";
  std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(value.type_name()) + " " + text;
}

// nlohmann writes NaN and infinity as null; refuse rather than write a table that cannot be read back
void RequireFinite(const json& value, const std::string& where) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    throw std::invalid_argument("table: " + where + " is not finite; JSON cannot hold it");
  }
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) RequireFinite(item, where + "." + key);
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) RequireFinite(value[i], where + "[" + std::to_string(i) + "]");
  }
}

std::string Dump(const json& doc) {
  // sorted keys and fixed indent: the same table gives the same bytes; invalid UTF-8 (say from a
  // command line) becomes U+FFFD since JSON text must be UTF-8
  return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

// parse, refusing duplicate keys (nlohmann would keep the last one silently) and nesting deeper
// than any table has: nlohmann copies and prints values recursively, so a file nested 100,000
// levels deep would overflow the stack
json ParseStrict(const std::string& path, const std::string& text) {
  std::vector<std::set<std::string>> open_objects;
  auto check_keys = [&](int depth, json::parse_event_t event, json& parsed) {
    if ((event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) &&
        depth >= kMaxTableDepth) {
      throw InputError(path + ": JSON nested deeper than " + std::to_string(kMaxTableDepth) +
                       " levels (expected a kicklab table, which nests a few levels)");
    }
    if (event == json::parse_event_t::object_start) {
      open_objects.emplace_back();
    } else if (event == json::parse_event_t::object_end) {
      open_objects.pop_back();
    } else if (event == json::parse_event_t::key) {
      const std::string& key = parsed.get_ref<const std::string&>();
      if (!open_objects.back().insert(key).second) {
        throw InputError(path + ": duplicate key \"" + key + "\" at depth " +
                         std::to_string(open_objects.size()));
      }
    }
    return true;
  };
  try {
    return json::parse(text, check_keys);
  } catch (const json::parse_error& e) {
    throw InputError(path + ": not valid JSON (truncated or corrupt?) at byte " + std::to_string(e.byte) +
                     ": " + e.what());
  } catch (const json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
}

void PutU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}
void PutU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}
std::uint32_t GetU32(const std::string& in, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t{static_cast<unsigned char>(in[at + i])} << (8 * i);
  return v;
}
std::uint64_t GetU64(const std::string& in, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{static_cast<unsigned char>(in[at + i])} << (8 * i);
  return v;
}

std::uint64_t SidecarBytes(std::uint64_t states, std::uint64_t actions) {
  return kSidecarHeaderBytes + kSidecarEntryBytes * states * actions + kSidecarTrailerBytes;
}

// little-endian, whatever the machine: magic, dims, values (state-major), visits, checksum
std::string EncodeSidecar(const QTable& table) {
  if (table.NumStates() < 1 || table.NumActions() < 1) {
    throw std::invalid_argument("table: cannot write an empty Q-table");
  }
  std::string out;
  out.reserve(SidecarBytes(table.NumStates(), table.NumActions()));
  out.append(kQTableMagic);
  PutU32(out, static_cast<std::uint32_t>(table.NumStates()));
  PutU32(out, static_cast<std::uint32_t>(table.NumActions()));
  const std::vector<double>& values = table.Values();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument("table: Q value of state " + std::to_string(i / table.NumActions()) +
                                  ", action " + std::to_string(i % table.NumActions()) + " is not finite");
    }
    PutU64(out, std::bit_cast<std::uint64_t>(values[i]));
  }
  for (std::uint32_t visits : table.VisitCounts()) PutU32(out, visits);
  PutU64(out, core::Fnv1a64(out));
  return out;
}

std::string JsonStem(const std::string& json_path) {
  std::string name = std::filesystem::path(json_path).filename().string();
  if (name.size() > 5 && name.ends_with(".json")) name.resize(name.size() - 5);
  return name;
}

std::string Beside(const std::string& json_path, const std::string& name) {
  return (std::filesystem::path(json_path).parent_path() / name).string();
}

// a sidecar must sit beside its JSON: a bare file name, nothing that climbs out of the folder
bool IsSidecarName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.ends_with(".qtab");
}

// the sidecar the JSON at json_path names now, if any; best effort, for clean-up only
std::string CurrentSidecarName(const std::string& json_path) {
  try {
    json doc = ParseStrict(json_path, core::ReadFile(json_path));
    std::string name = doc.at("payload").at("q_table").at("file").get<std::string>();
    return IsSidecarName(name) ? name : "";
  } catch (const std::exception&) {
    return "";
  }
}

void WriteWithSidecar(const std::string& json_path, const TableHeader& header, json payload,
                      const QTable* table) {
  if (!payload.is_object()) throw std::invalid_argument("table: payload must be a JSON object");
  if (payload.contains("q_table")) {
    throw std::invalid_argument("table: payload field q_table is reserved for the Q-table sidecar");
  }
  const std::string old_sidecar = CurrentSidecarName(json_path);
  std::string new_sidecar;
  if (table != nullptr) {
    // a writer killed mid-write left a temp file under a checksum name that may never come again
    const std::string stem = JsonStem(json_path) + ".";
    core::RemoveStaleTempFiles(std::filesystem::path(json_path).parent_path().string(), [&](const std::string& target) {
      return target.starts_with(stem) && target.ends_with(".qtab");
    });
    std::string bytes = EncodeSidecar(*table);
    const std::string checksum = core::HexU64(GetU64(bytes, bytes.size() - kSidecarTrailerBytes));
    // named by its checksum, so writing it never touches the sidecar the current JSON names
    new_sidecar = JsonStem(json_path) + "." + checksum + ".qtab";
    core::WriteFileAtomically(Beside(json_path, new_sidecar), bytes);
    payload["q_table"] = {{"file", new_sidecar},
                          {"bytes", bytes.size()},
                          {"checksum", checksum},
                          {"num_states", table->NumStates()},
                          {"num_actions", table->NumActions()}};
  }
  WriteTable(json_path, header, payload);
  if (core::FileWritesEnabled() && !old_sidecar.empty() && old_sidecar != new_sidecar) {
    ::unlink(Beside(json_path, old_sidecar).c_str());  // an orphan left by a crash here is harmless
  }
}

// reads payload.q_table and the sidecar it names, checking everything against everything
QTable ReadSidecar(const std::string& json_path, StrictObject& payload, int expected_states,
                   int expected_actions) {
  StrictObject record = payload.Object("q_table");
  const std::string name = record.String("file");
  if (!IsSidecarName(name)) record.Fail("file", "expected a file name ending in .qtab beside the JSON, got \"" + name + "\"");
  const std::uint64_t bytes = record.Unsigned("bytes");
  const std::string checksum = record.String("checksum");
  if (!IsHex16(checksum)) record.Fail("checksum", "expected 16 lower-case hex digits, got \"" + checksum + "\"");
  const std::int64_t states = record.Integer("num_states", 1, INT_MAX);
  const std::int64_t actions = record.Integer("num_actions", 1, INT_MAX);
  record.RejectUnknownFields();
  if (states != expected_states || actions != expected_actions) {
    throw InputError(json_path + ": table for another grid: the file holds " + std::to_string(states) +
                     " states x " + std::to_string(actions) + " actions, the current grid has " +
                     std::to_string(expected_states) + " x " + std::to_string(expected_actions));
  }
  const std::uint64_t expected_bytes = SidecarBytes(states, actions);
  if (bytes != expected_bytes) {
    record.Fail("bytes", "expected " + std::to_string(expected_bytes) + " for " + std::to_string(states) +
                             " x " + std::to_string(actions) + " entries, got " + std::to_string(bytes));
  }

  const std::string path = Beside(json_path, name);
  std::string data;
  try {
    data = core::ReadFile(path);
  } catch (const InputError& e) {
    throw InputError(json_path + ": field " + record.FieldPath("file") + ": sidecar missing or unreadable: " + e.what());
  }
  if (data.size() != bytes) {
    throw InputError(path + ": sidecar is " + std::to_string(data.size()) + " bytes, " + json_path +
                     " records " + std::to_string(bytes) + " (truncated?)");
  }
  if (data.compare(0, kQTableMagic.size(), kQTableMagic) != 0) {
    throw InputError(path + ": not a Q-table sidecar (magic is not " + std::string(kQTableMagic) + ")");
  }
  if (GetU32(data, 8) != states || GetU32(data, 12) != actions) {
    throw InputError(path + ": sidecar holds " + std::to_string(GetU32(data, 8)) + " x " +
                     std::to_string(GetU32(data, 12)) + " entries, " + json_path + " records " +
                     std::to_string(states) + " x " + std::to_string(actions));
  }
  const std::size_t body = data.size() - kSidecarTrailerBytes;
  const std::string computed = core::HexU64(core::Fnv1a64(std::string_view(data).substr(0, body)));
  const std::string trailer = core::HexU64(GetU64(data, body));
  if (computed != trailer) {
    throw InputError(path + ": sidecar checksum mismatch: contents hash to " + computed + ", trailer says " +
                     trailer + " (corrupt file)");
  }
  if (computed != checksum) {
    throw InputError(path + ": sidecar checksum mismatch: file has " + computed + ", " + json_path +
                     " field " + record.FieldPath("checksum") + " says " + checksum +
                     " (sidecar from another write?)");
  }

  const std::size_t n = static_cast<std::size_t>(states) * static_cast<std::size_t>(actions);
  std::vector<double> values(n);
  std::vector<std::uint32_t> visits(n);
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = std::bit_cast<double>(GetU64(data, kSidecarHeaderBytes + 8 * i));
    if (!std::isfinite(values[i])) {
      throw InputError(path + ": Q value of state " + std::to_string(i / actions) + ", action " +
                       std::to_string(i % actions) + " is not finite");
    }
    visits[i] = GetU32(data, kSidecarHeaderBytes + 8 * n + 4 * i);
  }
  QTable table = QTable::FromData(static_cast<int>(states), static_cast<int>(actions), std::move(values),
                                  std::move(visits));
  return table;
}

}  // namespace

std::string_view KindName(TableKind kind) {
  switch (kind) {
    case TableKind::kPhase1: return "phase1";
    case TableKind::kPolicy: return "policy";
    case TableKind::kReport: return "report";
    case TableKind::kCheckpoint: return "checkpoint";
  }
  throw std::invalid_argument("table: bad TableKind");
}

std::string ProgramVersion() { return KICKLAB_VERSION; }

void WriteTable(const std::string& path, const TableHeader& header, const json& payload) {
  if (!payload.is_object()) throw std::invalid_argument("table: payload must be a JSON object");
  if (!header.config.is_object()) throw std::invalid_argument("table: config must be a JSON object");
  if (!IsHex16(header.physics_fingerprint)) {
    throw std::invalid_argument("table: physics_fingerprint must be 16 lower-case hex digits");
  }
  RequireFinite(payload, "payload");
  RequireFinite(header.config, "created_by.config");
  json doc = {{"format", kTableFormatName},
              {"kind", KindName(header.kind)},
              {"format_version", kTableFormatVersion},
              {"program_version", ProgramVersion()},
              {"created_by", {{"command_line", header.command_line}, {"seed", header.seed}, {"config", header.config}}},
              {"physics_fingerprint", header.physics_fingerprint},
              {"payload", payload}};
  core::WriteFileAtomically(path, Dump(doc));
}

namespace {
// the format, version and kind checks every reader starts with
TableKind CheckFormatAndKind(StrictObject& root) {
  const std::string format = root.String("format");
  if (format != kTableFormatName) {
    root.Fail("format", "expected \"" + std::string(kTableFormatName) + "\", got \"" + format +
                            "\" (not a kicklab table file)");
  }
  const std::int64_t version = root.Integer("format_version");
  if (version != kTableFormatVersion) {
    root.Fail("format_version", "version " + std::to_string(version) + " is not supported (this program reads version " +
                                    std::to_string(kTableFormatVersion) + ")");
  }
  const std::string kind = root.String("kind");
  for (TableKind k : kAllKinds) {
    if (kind == KindName(k)) return k;
  }
  root.Fail("kind", "expected one of phase1, policy, report, checkpoint, got \"" + kind + "\"");
}
}  // namespace

TableKind PeekTableKind(const std::string& path) {
  const json doc = ParseStrict(path, core::ReadFile(path));
  StrictObject root(doc, path, "");
  return CheckFormatAndKind(root);
}

Table ReadTable(const std::string& path, TableKind expected_kind) {
  const json doc = ParseStrict(path, core::ReadFile(path));
  StrictObject root(doc, path, "");
  // format and version first: a newer file may legitimately have fields this program does not know
  Table table;
  table.header.format_version = kTableFormatVersion;
  table.header.kind = CheckFormatAndKind(root);
  const std::string kind(KindName(table.header.kind));
  if (table.header.kind != expected_kind) {
    root.Fail("kind", "expected a " + std::string(KindName(expected_kind)) + " table, got a " + kind + " table");
  }
  table.header.program_version = root.String("program_version");
  StrictObject created_by = root.Object("created_by");
  table.header.command_line = created_by.String("command_line");
  table.header.seed = created_by.Unsigned("seed");
  table.header.config = created_by.Any("config");
  if (!table.header.config.is_object()) {
    created_by.Fail("config", "expected an object, got " + Describe(table.header.config));
  }
  created_by.RejectUnknownFields();
  table.header.physics_fingerprint = root.String("physics_fingerprint");
  if (!IsHex16(table.header.physics_fingerprint)) {
    root.Fail("physics_fingerprint",
              "expected 16 lower-case hex digits, got \"" + table.header.physics_fingerprint + "\"");
  }
  table.payload = root.Any("payload");
  if (!table.payload.is_object()) root.Fail("payload", "expected an object, got " + Describe(table.payload));
  root.RejectUnknownFields();
  return table;
}

void RequireFingerprint(const std::string& path, const TableHeader& header, std::string_view expected_fingerprint) {
  if (header.physics_fingerprint != expected_fingerprint) {
    throw InputError(path + ": field physics_fingerprint: table made with other physics (" +
                     header.physics_fingerprint + ", current physics is " + std::string(expected_fingerprint) +
                     "); relearn it, or compare with regress");
  }
}

void WriteQTableFile(const std::string& json_path, const TableHeader& header, const json& payload_extra,
                     const QTable& table) {
  if (header.kind != TableKind::kPolicy) throw std::invalid_argument("table: WriteQTableFile needs kind policy");
  WriteWithSidecar(json_path, header, payload_extra, &table);
}

QTableFile ReadQTableFile(const std::string& json_path, int expected_states, int expected_actions) {
  Table t = ReadTable(json_path, TableKind::kPolicy);
  StrictObject payload(t.payload, json_path, "payload");
  QTableFile file{t.header, {}, ReadSidecar(json_path, payload, expected_states, expected_actions)};
  t.payload.erase("q_table");
  file.payload = std::move(t.payload);
  return file;
}

void WriteCheckpoint(const std::string& json_path, const TableHeader& header, const json& payload,
                     const QTable* table) {
  if (header.kind != TableKind::kCheckpoint) throw std::invalid_argument("table: WriteCheckpoint needs kind checkpoint");
  WriteWithSidecar(json_path, header, payload, table);
}

Checkpoint ReadCheckpoint(const std::string& json_path, int expected_states, int expected_actions) {
  Table t = ReadTable(json_path, TableKind::kCheckpoint);
  Checkpoint checkpoint{t.header, {}, std::nullopt};
  StrictObject payload(t.payload, json_path, "payload");
  if (payload.Has("q_table")) {
    checkpoint.table = ReadSidecar(json_path, payload, expected_states, expected_actions);
    t.payload.erase("q_table");
  }
  checkpoint.payload = std::move(t.payload);
  return checkpoint;
}

// ---- StrictObject

StrictObject::StrictObject(const json& value, std::string file, std::string path)
    : json_(&value), file_(std::move(file)), path_(std::move(path)) {
  if (!value.is_object()) {
    if (path_.empty()) throw InputError(file_ + ": expected a JSON object at the top level, got " + Describe(value));
    throw InputError(file_ + ": field " + path_ + ": expected an object, got " + Describe(value));
  }
}

std::string StrictObject::FieldPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void StrictObject::Fail(std::string_view key, const std::string& problem) const {
  throw InputError(file_ + ": field " + FieldPath(key) + ": " + problem);
}

const json& StrictObject::Get(std::string_view key) {
  known_.emplace(key);
  auto it = json_->find(key);
  if (it == json_->end()) Fail(key, "missing");
  return *it;
}

bool StrictObject::Has(std::string_view key) {
  known_.emplace(key);
  return json_->contains(key);
}

double StrictObject::Number(std::string_view key) {
  const json& v = Get(key);
  if (v.is_null()) Fail(key, "expected a finite number, got null (NaN or infinity cannot be stored in JSON)");
  if (!v.is_number() || !std::isfinite(v.get<double>())) Fail(key, "expected a finite number, got " + Describe(v));
  return v.get<double>();
}

std::int64_t StrictObject::Integer(std::string_view key) {
  const json& v = Get(key);
  if (!v.is_number_integer()) Fail(key, "expected an integer, got " + Describe(v));
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
    Fail(key, "integer " + v.dump() + " is out of range");
  }
  return v.get<std::int64_t>();
}

std::int64_t StrictObject::Integer(std::string_view key, std::int64_t min, std::int64_t max) {
  const std::int64_t v = Integer(key);
  if (v < min || v > max) {
    Fail(key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                  std::to_string(v));
  }
  return v;
}

std::uint64_t StrictObject::Unsigned(std::string_view key) {
  const json& v = Get(key);
  if (!v.is_number_unsigned()) Fail(key, "expected a non-negative integer, got " + Describe(v));
  return v.get<std::uint64_t>();
}

bool StrictObject::Bool(std::string_view key) {
  const json& v = Get(key);
  if (!v.is_boolean()) Fail(key, "expected true or false, got " + Describe(v));
  return v.get<bool>();
}

std::string StrictObject::String(std::string_view key) {
  const json& v = Get(key);
  if (!v.is_string()) Fail(key, "expected a string, got " + Describe(v));
  return v.get<std::string>();
}

std::vector<double> StrictObject::Numbers(std::string_view key) {
  const json& v = Get(key);
  if (!v.is_array()) Fail(key, "expected an array of numbers, got " + Describe(v));
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string element = std::string(key) + "[" + std::to_string(i) + "]";
    if (v[i].is_null()) Fail(element, "expected a finite number, got null (NaN or infinity cannot be stored in JSON)");
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) {
      Fail(element, "expected a finite number, got " + Describe(v[i]));
    }
    out.push_back(v[i].get<double>());
  }
  return out;
}

StrictObject StrictObject::Object(std::string_view key) { return StrictObject(Get(key), file_, FieldPath(key)); }

std::vector<StrictObject> StrictObject::Objects(std::string_view key) {
  const json& v = Get(key);
  if (!v.is_array()) Fail(key, "expected an array of objects, got " + Describe(v));
  std::vector<StrictObject> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.emplace_back(v[i], file_, FieldPath(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

const json& StrictObject::Any(std::string_view key) { return Get(key); }

void StrictObject::RejectUnknownFields() const {
  for (const auto& [key, value] : json_->items()) {
    if (!known_.contains(key)) Fail(key, "unknown field");
  }
}

}  // namespace learning
