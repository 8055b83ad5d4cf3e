// libFuzzer target: the table readers. The first byte picks what the rest is:
//   even: a table's JSON text, given to the reader (byte / 2) % 8 picks: the kind check, phase1 and
//         report tables, the policy and checkpoint readers (with phase 2's learner-state reader),
//         phase 2's stand reader, the field report reader and the policy reader;
//   odd:  the bytes of a Q-table sidecar for a 2 x 3 table, whose trailer and JSON record the
//         target makes consistent, so the fuzzer reaches the value checks behind the checksum.
// Bad input must be an InputError, nothing else.
#include <cstdint>
#include <string>

#include "core/fingerprint.h"
#include "learning/q_table.h"
#include "learning/table_file.h"
#include "core/error.h"
#include "tests/fuzz/fuzz_util.h"
#include "learning/protocols/field_eval.h"
#include "learning/protocols/policy_file.h"
#include "learning/protocols/stand.h"

namespace {

using core::InputError;

template <typename F>
void Try(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

// one reader per input (the byte after the mode bit picks it), so each runs at full speed
void OneReader(const std::string& path, int reader) {
  switch (reader) {
    case 0: Try([&] { learning::PeekTableKind(path); }); break;
    case 1: Try([&] { learning::ReadTable(path, learning::TableKind::kPhase1); }); break;
    case 2: Try([&] { learning::ReadTable(path, learning::TableKind::kReport); }); break;
    case 3: Try([&] { learning::ReadQTableFile(path, 2, 3); }); break;
    case 4:
      Try([&] {
        const learning::Checkpoint c = learning::ReadCheckpoint(path, 2, 3);
        protocols::ReadLearnerState(path, c.header.config, c.payload);
      });
      break;
    case 5: Try([&] { protocols::ReadStand(path); }); break;
    case 6: Try([&] { protocols::ReadFieldReport(path); }); break;
    default: Try([&] { protocols::ReadPolicy(path); }); break;
  }
}

void Sidecar(std::string bytes) {
  constexpr std::size_t kBytes = 16 + 12 * 2 * 3 + 8;
  bytes.resize(kBytes, '\0');
  const std::uint64_t sum = core::Fnv1a64(std::string_view(bytes).substr(0, kBytes - 8));
  for (int i = 0; i < 8; ++i) bytes[kBytes - 8 + i] = static_cast<char>((sum >> (8 * i)) & 0xff);
  kicklab_fuzz::WriteScratch("s.qtab", bytes);
  const std::string json =
      "{\"format\":\"kicklab-table\",\"format_version\":1,\"kind\":\"policy\",\"program_version\":\"0\","
      "\"created_by\":{\"command_line\":\"\",\"seed\":1,\"config\":{}},\"physics_fingerprint\":"
      "\"0123456789abcdef\",\"payload\":{\"q_table\":{\"file\":\"s.qtab\",\"bytes\":" +
      std::to_string(kBytes) + ",\"checksum\":\"" + core::HexU64(sum) +
      "\",\"num_states\":2,\"num_actions\":3}}}";
  const std::string path = kicklab_fuzz::WriteScratch("s.json", json);
  Try([&] { learning::ReadQTableFile(path, 2, 3); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string rest(reinterpret_cast<const char*>(data + 1), size - 1);
  if (data[0] % 2 == 0) {
    OneReader(kicklab_fuzz::WriteScratch("t.json", rest), (data[0] / 2) % 8);
  } else {
    Sidecar(rest);
  }
  return 0;
}
