#include "common/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.hpp"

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

}  // namespace
}  // namespace ob
