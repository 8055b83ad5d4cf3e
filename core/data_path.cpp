#include "core/data_path.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#ifndef KICKLAB_SOURCE_DIR
#error "KICKLAB_SOURCE_DIR must be defined by the build (the repository root)"
#endif
#ifndef KICKLAB_INSTALL_DATA_DIR
#error "KICKLAB_INSTALL_DATA_DIR must be defined by the build (<prefix>/share/kicklab)"
#endif

namespace core {
namespace {

namespace fs = std::filesystem;

std::string EnvDataDir() {
  const char* env = std::getenv("KICKLAB_DATA_DIR");
  return env ? std::string(env) : std::string();
}

// the folders holding the running executable and the shared object this function is in (the
// same file when kicklab_core is linked statically into a program)
std::vector<fs::path> BinaryDirs() {
  std::vector<fs::path> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path());
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&DataDirs), &info) && info.dli_fname && *info.dli_fname) {
    const fs::path module = fs::weakly_canonical(info.dli_fname, ec);
    if (!ec && (dirs.empty() || module.parent_path() != dirs.front()))
      dirs.push_back(module.parent_path());
  }
  return dirs;
}

}  // namespace

std::vector<std::string> DataDirs() {
  std::vector<std::string> dirs;
  if (const std::string env = EnvDataDir(); !env.empty()) dirs.push_back(env);
  dirs.push_back(KICKLAB_INSTALL_DATA_DIR);
  for (const fs::path& d : BinaryDirs()) {
    dirs.push_back((d.parent_path() / "share" / "kicklab").string());
    dirs.push_back((d / "kicklab_data").string());
  }
  dirs.push_back(KICKLAB_SOURCE_DIR);
  return dirs;
}

std::string DataPath(const std::string& relative) {
  std::error_code ec;
  for (const std::string& dir : DataDirs()) {
    const std::string path = dir + "/" + relative;
    if (fs::is_regular_file(path, ec)) return path;
  }
  const std::string env = EnvDataDir();
  return (env.empty() ? std::string(KICKLAB_SOURCE_DIR) : env) + "/" + relative;
}

}  // namespace core
