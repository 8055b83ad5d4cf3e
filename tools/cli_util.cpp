#include "tools/cli_util.h"

#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "sim/input_bounds.h"

namespace tools {

double RequireFinite(const std::string& flag, double v) {
  if (!std::isfinite(v))
    throw core::InputError(flag + ": expected a finite number, got " + std::to_string(v));
  return v;
}

std::vector<double> CheckKickFlags(const KickFlags& f) {
  const auto ball = ParseNumberList("--ball", f.ball, 2);
  sim::CheckBallOnField("--ball", ball[0], ball[1]);
  sim::CheckRadius("--radius", f.radius);
  sim::CheckOffset("--offset", f.offset);
  sim::CheckKickAngle("--angle", f.angle);
  return ball;
}

}  // namespace tools

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/atomic_file.h"

namespace tools {
void RequireWritableFolder(const std::string& flag, const std::string& path) {
  const std::size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  if (path.empty() || path.back() == '/' || access(folder.c_str(), W_OK) != 0)
    throw core::InputError(flag + ": '" + path + "': expected a file in an existing, "
                                   "writable folder");
  struct stat st {};
  if (stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw core::InputError(flag + ": '" + path + "': is a folder or a device; expected a "
                                   "regular file (new or to be replaced)");
  // access() says yes for /proc and /sys, where no file can be made: create and remove the
  // temporary file the atomic write will use
  const std::string probe = core::TempPathFor(path);
  const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw core::InputError(flag + ": '" + path + "': cannot create a file in " + folder +
                                   " (" + std::strerror(errno) + "); expected a writable folder");
  close(fd);
  unlink(probe.c_str());
}
void AddKickFlags(CLI::App* cmd, KickFlags& f) {
  cmd->add_option("--skill", f.skill, "ut | fast | FILE.skl (default ut)");
  cmd->add_option("--radius", f.radius, "m behind the ball along the kick (default 0.202)");
  cmd->add_option("--offset", f.offset, "m to the side of the ball (default 0.053)");
  cmd->add_option("--angle", f.angle, "kick direction in rad, 0 = +x (default 0)");
  cmd->add_option("--ball", f.ball, "ball position X,Y in m (default 0,0)");
  cmd->add_option("--goalie", f.goalie, "none | standing | diving (default none)");
}

}  // namespace tools
