// The journal keeps every whole record and drops a torn or corrupted tail.
#include "montecarlo/journal.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace gnomon::montecarlo {
namespace {

RunRecord record(std::uint64_t k) {
  RunRecord r;
  r.run = k;
  r.seed = 1000 + k;
  r.status = k % 2 ? "ok" : "solver_failed";
  r.message = k % 2 ? "" : "CVODE: too much work";
  r.inputs = {1.5 * static_cast<double>(k), -0.0};
  r.outputs = {std::numeric_limits<double>::quiet_NaN(), 1e300};
  r.event_times = {5.0};
  r.steps = 300 + static_cast<std::int64_t>(k);
  r.rhs_evals = 900;
  r.wall_time_s = 0.004;
  r.trajectory = {1, 2, 3, 4};
  return r;
}

class JournalTest : public ::testing::Test {
 protected:
  std::string path =
      (std::filesystem::temp_directory_path() / ("gnomon_journal_" + std::to_string(::getpid())))
          .string();
  void TearDown() override { std::filesystem::remove(path); }
};

TEST_F(JournalTest, RecordsReadBackBitForBit) {
  {
    Journal j = Journal::create(path, "seed=1\n");
    j.append({record(0), record(1)});
    j.append({record(2)});
  }
  const JournalContents c = read_journal(path);
  EXPECT_EQ(c.settings, "seed=1\n");
  ASSERT_EQ(c.runs.size(), 3u);
  EXPECT_EQ(c.valid_bytes, std::filesystem::file_size(path));
  const RunRecord& r = c.runs[2];
  EXPECT_EQ(r.run, 2u);
  EXPECT_EQ(r.seed, 1002u);
  EXPECT_EQ(r.status, "solver_failed");
  EXPECT_EQ(r.message, "CVODE: too much work");
  EXPECT_EQ(r.inputs[0], 3.0);
  EXPECT_TRUE(std::signbit(r.inputs[1]));
  EXPECT_TRUE(std::isnan(r.outputs[0]));
  EXPECT_EQ(r.outputs[1], 1e300);
  EXPECT_EQ(r.event_times, std::vector<double>{5.0});
  EXPECT_EQ(r.steps, 302);
  EXPECT_EQ(r.trajectory, (std::vector<double>{1, 2, 3, 4}));
}

TEST_F(JournalTest, ATornTailIsDroppedAndAppendingContinuesAfterTheLastWholeRecord) {
  {
    Journal j = Journal::create(path, "s");
    j.append({record(0), record(1)});
  }
  const auto whole = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, whole - 5);  // a kill in the middle of record 1
  JournalContents c = read_journal(path);
  ASSERT_EQ(c.runs.size(), 1u);
  {
    Journal j = Journal::append_to(path, c.valid_bytes);
    j.append({record(1)});
  }
  c = read_journal(path);
  ASSERT_EQ(c.runs.size(), 2u);
  EXPECT_EQ(c.runs[1].run, 1u);
  EXPECT_EQ(std::filesystem::file_size(path), whole);
}

TEST_F(JournalTest, AFlippedByteEndsTheValidPart) {
  {
    Journal j = Journal::create(path, "s");
    j.append({record(0), record(1), record(2)});
  }
  const auto size = std::filesystem::file_size(path);
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(size - 40));
  f.put('\x7f');
  f.close();
  EXPECT_EQ(read_journal(path).runs.size(), 2u);
}

TEST_F(JournalTest, AFileThatIsNotAJournalIsAnError) {
  std::ofstream(path) << "run,seed\n";
  EXPECT_THROW(read_journal(path), JournalError);
  EXPECT_THROW(read_journal(path + ".none"), JournalError);
}

}  // namespace
}  // namespace gnomon::montecarlo
