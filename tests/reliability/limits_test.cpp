// Size limits: inputs too large to be what they claim are refused with one line naming the file
// before they are read. Oversized files are sparse, so the tests cost no disk and little time.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "models/dml/model.hpp"
#include "scenario/case_file.hpp"
#include "validation/table.hpp"

namespace fs = std::filesystem;
using gnomon::dml::LoadError;
using gnomon::dml::Model;

namespace {

class Limits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gnomon-limits-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A file of `bytes` zeros that takes no disk space.
  std::string sparse(const std::string& name, std::uintmax_t bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p).close();
    fs::resize_file(p, bytes);
    return p.string();
  }

  fs::path dir_;
};

template <class Error, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error thrown";
  return {};
}

// A one-table model with breakpoint sets of the given sizes and an empty dataTable.
std::string table_model(const std::vector<int>& sizes) {
  std::string vars, bps, refs, ins;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::string k = std::to_string(i);
    vars += "<variableDef name='x" + k + "' varID='x" + k + "' units='nd'/>";
    bps += "<breakpointDef bpID='b" + k + "'><bpVals>";
    for (int j = 0; j < sizes[i]; ++j) bps += std::to_string(j) + " ";
    bps += "</bpVals></breakpointDef>";
    refs += "<bpRef bpID='b" + k + "'/>";
    ins += "<independentVarRef varID='x" + k + "'/>";
  }
  return "<DAVEfunc>" + vars + "<variableDef name='y' varID='y' units='nd'/>" + bps +
         "<griddedTableDef gtID='t'><breakpointRefs>" + refs +
         "</breakpointRefs><dataTable>1</dataTable></griddedTableDef><function name='f'>" + ins +
         "<dependentVarRef varID='y'/><functionDefn><griddedTableRef gtID='t'/>"
         "</functionDefn></function></DAVEfunc>";
}

}  // namespace

TEST_F(Limits, DmlFileOver64MiBIsRefusedBeforeParsing) {
  const std::string path = sparse("big.dml", (std::uintmax_t{64} << 20) + 1);
  EXPECT_EQ(message_of<LoadError>([&] { Model::load(path); }),
            path + ": 67108865 bytes is too large for a DAVE-ML file (limit 64 MiB)");
}

TEST_F(Limits, DmlFileOf64MiBIsRead) {
  // Exactly at the limit the file is handed to the XML parser, which rejects the zeros.
  const std::string path = sparse("edge.dml", std::uintmax_t{64} << 20);
  EXPECT_NE(message_of<LoadError>([&] { Model::load(path); }).find("malformed XML"),
            std::string::npos);
}

TEST_F(Limits, DmlFolderIsNamed) {
  EXPECT_EQ(message_of<LoadError>([&] { Model::load(dir_.string()); }),
            dir_.string() + ": is a directory");
}

TEST(DmlLimits, InMemoryDocumentOver64MiBIsRefused) {
  const std::string text((std::size_t{64} << 20) + 1, ' ');
  EXPECT_EQ(message_of<LoadError>([&] { Model::load_from_memory(text, "mem.dml"); }),
            "mem.dml: 67108865 bytes is too large for a DAVE-ML file (limit 64 MiB)");
}

TEST(DmlLimits, TableOver10MillionPointsIsRefused) {
  const std::string msg = message_of<LoadError>([] {
    Model::load_from_memory(table_model({4000, 4000}), "t.dml");
  });
  EXPECT_EQ(msg,
            "t.dml:1: table 't' (4000 x 4000) has more than 10000000 points, the limit "
            "for a table");
}

TEST(DmlLimits, PointCountThatWrapsTo64BitsIsRefused) {
  // 4^32 = 2^64: a plain product is 0 and matched an empty dataTable.
  const std::vector<int> sizes(32, 4);
  const std::string msg =
      message_of<LoadError>([&] { Model::load_from_memory(table_model(sizes), "w.dml"); });
  EXPECT_NE(msg.find("has more than 10000000 points"), std::string::npos) << msg;
}

TEST(DmlLimits, TableJustUnderTheLimitStillCountsItsData) {
  const std::string msg = message_of<LoadError>([] {
    Model::load_from_memory(table_model({2, 3}), "s.dml");
  });
  EXPECT_EQ(msg, "s.dml:1: table 't' has 1 values but its breakpoints need 6 (2 x 3)");
}

TEST_F(Limits, CsvOver256MiBIsRefusedBeforeReading) {
  const std::string path = sparse("big.csv", (std::uintmax_t{256} << 20) + 1);
  EXPECT_EQ(
      message_of<gnomon::validation::ValidationError>([&] { gnomon::validation::read_csv(path); }),
      path + ": 268435457 bytes is too large for a trajectory CSV (limit 256 MiB)");
}

TEST_F(Limits, CsvFolderIsNamed) {
  EXPECT_EQ(message_of<gnomon::validation::ValidationError>(
                [&] { gnomon::validation::read_csv(dir_.string()); }),
            dir_.string() + ": is a directory");
}

TEST_F(Limits, CaseFileOver1MiBIsRefused) {
  const std::string path = sparse("big.case", (1 << 20) + 1);
  EXPECT_EQ(message_of<gnomon::runner::CaseError>([&] { gnomon::runner::CaseFile::load(path); }),
            path + ": 1048577 bytes is too large for a case file (limit 1 MiB)");
}

TEST(CaseFileLimits, ManySectionHeadersParseInLinearTime) {
  // Just under 1 MiB of distinct headers: the duplicate check once compared every pair (16 s).
  std::string text;
  for (int i = 0; i < 115'000; ++i) text += "[s" + std::to_string(i) + "]\n";
  ASSERT_LT(text.size(), std::size_t{1} << 20);
  const auto start = std::chrono::steady_clock::now();
  const auto cf = gnomon::runner::CaseFile::parse(text, "many.case");
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  EXPECT_TRUE(cf.has_section("s114999"));
  EXPECT_LT(took.count(), 5.0);
}

TEST(CaseFileLimits, RepeatedSectionIsStillAnError) {
  EXPECT_EQ(message_of<gnomon::runner::CaseError>(
                [] { gnomon::runner::CaseFile::parse("[a]\n[b]\n[a]\n", "r.case"); }),
            "r.case:3: section [a] appears twice");
}
