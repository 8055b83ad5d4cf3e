#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

namespace core {
namespace {

namespace fs = std::filesystem;
using core::InputError;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("kicklab_atomic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(AtomicFileTest, RoundTripsBinaryBytesAndOverwrites) {
  const std::string path = Path("table.json");
  const std::string bytes("abc\0def\n\xff", 9);
  WriteFileAtomically(path, bytes);
  EXPECT_EQ(ReadFile(path), bytes);
  WriteFileAtomically(path, "second");
  EXPECT_EQ(ReadFile(path), "second");
  WriteFileAtomically(path, "");
  EXPECT_EQ(ReadFile(path), "");
  // no temporary file is left behind
  EXPECT_EQ(Entries(), std::vector<std::string>{"table.json"});
}

TEST_F(AtomicFileTest, TempFileSitsBesideTargetWithPid) {
  EXPECT_EQ(TempPathFor(Path("policy.json")), Path(".policy.json.tmp." + std::to_string(::getpid())));
  EXPECT_EQ(TempPathFor("policy.json"), ".policy.json.tmp." + std::to_string(::getpid()));
}

TEST_F(AtomicFileTest, MissingFolderThrowsNamingPathAndLeavesNothing) {
  const std::string path = Path("no_such_folder/table.json");
  try {
    WriteFileAtomically(path, "x");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(Entries().empty());
}

TEST_F(AtomicFileTest, FolderThatIsAFileThrows) {
  WriteFileAtomically(Path("plain"), "x");
  const std::string path = Path("plain/table.json");
  try {
    WriteFileAtomically(path, "x");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Entries(), std::vector<std::string>{"plain"});
}

TEST_F(AtomicFileTest, FailedRenameRemovesTempFile) {
  // a non-empty folder at the target path: the temp file is written, the rename fails
  fs::create_directories(dir_ / "target" / "inside");
  const std::string path = Path("target");
  bool hook_ran = false;
  try {
    WriteFileAtomically(path, "data", [&](const std::string& temp) {
      hook_ran = true;
      EXPECT_EQ(ReadFile(temp), "data");
    });
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("renaming"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(hook_ran);
  EXPECT_EQ(Entries(), std::vector<std::string>{"target"});
}

TEST_F(AtomicFileTest, WriterKilledBeforeRenameLeavesOldFileIntact) {
  const std::string path = Path("policy.json");
  const std::string old_content = "old table\n";
  WriteFileAtomically(path, old_content);
  const std::string new_content(1 << 20, 'n');

  pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // the child dies between fsync and rename, as in a power cut or kill -9
    try {
      WriteFileAtomically(path, new_content, [](const std::string&) { ::raise(SIGKILL); });
    } catch (...) {
    }
    ::_exit(3);  // reached only if the hook did not run
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  EXPECT_EQ(ReadFile(path), old_content);
  // the complete new bytes are only in the dead writer's temporary file
  const std::string temp = Path(".policy.json.tmp." + std::to_string(child));
  EXPECT_EQ(ReadFile(temp), new_content);

  // a later writer is not disturbed by the leftover, and removes it (its writer is dead); a temp
  // file of a live process (here: this one's parent) and one of another file are left alone
  const std::string live = Path(".policy.json.tmp." + std::to_string(::getppid()));
  const std::string other = Path(".report.json.tmp." + std::to_string(child));
  WriteFileAtomically(live, "x");  // named like a temp file (written through its own temp)
  WriteFileAtomically(other, "y");
  WriteFileAtomically(path, "newer\n");
  EXPECT_EQ(ReadFile(path), "newer\n");
  EXPECT_FALSE(std::filesystem::exists(temp)) << "the dead writer's temp file is still there";
  EXPECT_TRUE(std::filesystem::exists(live));
  EXPECT_TRUE(std::filesystem::exists(other));
}

TEST_F(AtomicFileTest, ReadMissingFileNamesPath) {
  const std::string path = Path("missing.json");
  try {
    ReadFile(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadFile(dir_.string()), InputError);
}

}  // namespace
}  // namespace core
