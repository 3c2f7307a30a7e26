#include "simulator/output_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace gnomon::runner {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gnomon_out_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(CsvRow, ShortestRoundTripAndNoNegativeZero) {
  std::string s;
  append_csv_row(s, std::vector<double>{0.1, -0.0, 2.0955646325459316e7, 1e-300});
  EXPECT_EQ(s, "0.1,0,20955646.325459316,1e-300\n");
}

TEST_F(OutputFileTest, AppearsOnlyOnCommit) {
  const fs::path target = dir_ / "a.csv";
  { std::ofstream(target) << "previous\n"; }
  {
    AtomicOutputFile f(target.string());
    f.write("new\n");
    EXPECT_EQ(slurp(target), "previous\n");
    f.commit();
  }
  EXPECT_EQ(slurp(target), "new\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(OutputFileTest, AbandonedFileLeavesPreviousIntact) {
  const fs::path target = dir_ / "a.csv";
  { std::ofstream(target) << "previous\n"; }
  {
    AtomicOutputFile f(target.string());
    f.write("half a ro");
  }
  EXPECT_EQ(slurp(target), "previous\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(OutputFileTest, PartialKeptUnderOtherName) {
  const fs::path target = dir_ / "a.csv";
  {
    AtomicOutputFile f(target.string());
    f.write("row 1\n");
    f.keep_as((dir_ / "a.csv.partial").string());
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(slurp(dir_ / "a.csv.partial"), "row 1\n");
}

TEST_F(OutputFileTest, ParentIsARegularFile) {
  const fs::path blocker = dir_ / "file";
  { std::ofstream(blocker) << "x"; }
  try {
    AtomicOutputFile f((blocker / "out.csv").string());
    FAIL() << "expected OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gnomon::runner
