// libFuzzer target: the command line's number and list parsing: "X,Y" lists, the kick flags'
// bounds, and phase 2's --blocks list. Input: a count byte, then the text. Bad input must be an
// InputError, nothing else.
#include <cstdint>
#include <cstring>
#include <string>

#include "learning/field_grid.h"
#include "core/error.h"
#include "tools/cli_util.h"
#include "learning/protocols/table3_points.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int count = 1 + data[0] % 4;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    tools::ParseNumberList("--flag", text, count);
  } catch (const core::InputError&) {
  }
  if (size >= 25) {  // three raw doubles (NaN, infinities, subnormals) and a ball list
    tools::KickFlags flags;
    std::memcpy(&flags.radius, data + 1, 8);
    std::memcpy(&flags.offset, data + 9, 8);
    std::memcpy(&flags.angle, data + 17, 8);
    flags.ball = std::string(reinterpret_cast<const char*>(data + 25), size - 25);
    try {
      tools::CheckKickFlags(flags);
    } catch (const core::InputError&) {
    }
  }
  try {
    const learning::FieldGrid grid;
    protocols::ParseBlocks(text, grid, "--blocks");
  } catch (const core::InputError&) {
  }
  return 0;
}
