#include "common/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "tests/support/helpers.hpp"

namespace ob {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ob_atomic_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WriteCreatesParentsAndLeavesNoTemporaries) {
  const auto path = (dir_ / "a" / "b.txt").string();
  writeFileAtomic(path, "first");
  writeFileAtomic(path, "second");
  EXPECT_EQ(readFile(path), "second");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "a")) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
}

TEST_F(AtomicFileTest, AppendAddsWholeLines) {
  const auto path = (dir_ / "runs.jsonl").string();
  appendLineAtomic(path, "{\"a\":1}");
  appendLineAtomic(path, "{\"a\":2}");
  EXPECT_EQ(readFile(path), "{\"a\":1}\n{\"a\":2}\n");
}

TEST_F(AtomicFileTest, ReadMissingFileIsUserError) {
  EXPECT_THROW(readFile((dir_ / "nope").string()), UserError);
}

TEST_F(AtomicFileTest, OutputFolderThatIsAFileIsUserError) {
  fs::create_directories(dir_);
  const auto file = (dir_ / "outfile").string();
  writeFileAtomic(file, "x");
  // {what is written, the folder the message must name}
  const std::vector<std::pair<std::function<void()>, std::string>> cases = {
      {[&] { writeFileAtomic(file + "/costmap.pgm", "y"); }, file},
      {[&] { writeFileAtomic(file + "/sub/costmap.pgm", "y"); }, file + "/sub"},
      {[&] { appendLineAtomic(file + "/runs.jsonl", "{}"); }, file},
  };
  for (const auto& [write, folder] : cases) {
    const std::string msg = test::errorOf(write);
    EXPECT_EQ(msg.rfind(folder + ": cannot create the output folder: ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_EQ(readFile(file), "x") << "the file in the way was changed";
}

TEST_F(AtomicFileTest, OutputFolderUnderProcIsUserError) {
  const std::string msg = test::errorOf([] { writeFileAtomic("/proc/ob_no_such/x/a.txt", "y"); });
  EXPECT_EQ(msg.rfind("/proc/ob_no_such/x: cannot create the output folder: ", 0), 0u) << msg;
}

}  // namespace
}  // namespace ob
