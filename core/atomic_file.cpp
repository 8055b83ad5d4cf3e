#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>

#include "core/error.h"

namespace core {
namespace {

using core::InputError;

std::string OsError(int err) { return std::strerror(err); }

std::string FolderOf(const std::string& path) {
  std::string folder = std::filesystem::path(path).parent_path().string();
  return folder.empty() ? "." : folder;
}

// write everything, retrying short writes and signals
bool WriteAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// a temp file's target name and writer: ".NAME.tmp.PID" → NAME, PID; false for other names
bool ParseTempName(const std::string& name, std::string* target, pid_t* pid) {
  const std::size_t at = name.rfind(".tmp.");
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at < 2) return false;
  const std::string digits = name.substr(at + 5);
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    return false;
  *target = name.substr(1, at - 1);
  *pid = static_cast<pid_t>(std::stol(digits));
  return *pid > 0;
}

}  // namespace

void RemoveStaleTempFiles(const std::string& folder, const std::function<bool(const std::string&)>& is_target) {
  std::error_code ec;
  std::filesystem::directory_iterator it(folder.empty() ? "." : folder, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    std::string target;
    pid_t pid = 0;
    if (!ParseTempName(it->path().filename().string(), &target, &pid) || !is_target(target)) continue;
    // a live writer may be mid-write; a dead one's file is never renamed
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) ::unlink(it->path().c_str());
  }
}

namespace {
}  // namespace

std::string TempPathFor(const std::string& path) {
  std::filesystem::path p(path);
  // appended piece by piece: "." + std::string&& trips a false -Wrestrict in GCC 12
  std::string name = ".";
  name += p.filename().string();
  name += ".tmp.";
  name += std::to_string(::getpid());
  return (p.parent_path() / name).string();
}

namespace {
bool g_writes_enabled = true;
}  // namespace

void SetFileWritesEnabled(bool enabled) { g_writes_enabled = enabled; }
bool FileWritesEnabled() { return g_writes_enabled; }

void WriteFileAtomically(const std::string& path, std::string_view bytes,
                         const BeforeRenameHook& before_rename) {
  if (!g_writes_enabled) return;
  if (std::filesystem::path(path).filename().empty()) {
    throw InputError(path + ": cannot write: not a file name");
  }
  // a writer killed before its rename leaves .NAME.tmp.PID behind; the next writer of NAME removes it
  const std::string name = std::filesystem::path(path).filename().string();
  RemoveStaleTempFiles(FolderOf(path), [&](const std::string& target) { return target == name; });
  const std::string temp = TempPathFor(path);
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(path + ": cannot write (creating " + temp + "): " + OsError(errno));
  }
  // on any failure after this point the temporary file is removed
  auto fail = [&](const std::string& step, int err) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    throw InputError(path + ": cannot write (" + step + "): " + OsError(err));
  };
  if (!WriteAll(fd, bytes)) fail("writing " + temp, errno);
  if (::fsync(fd) != 0) fail("fsync of " + temp, errno);
  int closed = ::close(fd);
  fd = -1;
  if (closed != 0) fail("closing " + temp, errno);
  if (before_rename) before_rename(temp);
  if (::rename(temp.c_str(), path.c_str()) != 0) fail("renaming " + temp, errno);
  // the rename itself is durable only once the folder entry is on disk
  const std::string folder = FolderOf(path);
  int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) throw InputError(path + ": cannot open folder " + folder + " to fsync: " + OsError(errno));
  int synced = ::fsync(dir);
  int err = errno;
  ::close(dir);
  if (synced != 0) throw InputError(path + ": fsync of folder " + folder + " failed: " + OsError(err));
}

std::string ReadFile(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path + ": cannot read: " + OsError(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    int err = errno;
    ::close(fd);
    throw InputError(path + ": cannot read: " + OsError(err));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(path + ": cannot read: not a regular file");
  }
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      throw InputError(path + ": cannot read: " + OsError(err));
    }
    if (n == 0) break;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return bytes;
}

}  // namespace core
