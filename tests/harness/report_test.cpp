// The validation report on two cases: the files exist, the HTML is self-contained, and every r
// it shows is the r that validation::compare gives for the same run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "scenario/validate_case.hpp"
#include "studies/validation_report.hpp"

namespace gnomon::harness {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gnomon_report_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override {
    fs::remove_all(dir_);
    ::unsetenv("GNOMON_GNUPLOT");
  }
  ReportOptions options(std::vector<std::string> cases) const {
    return ReportOptions{dir_.string(), std::move(cases), "test"};
  }
  fs::path dir_;
};

TEST_F(Report, RValuesMatchCompare) {
  const Gnuplot gnuplot;
  const auto outcome = write_validation_report(options({"atmos_01", "atmos_02"}), gnuplot);
  ASSERT_EQ(outcome.cases.size(), 2u);
  EXPECT_TRUE(outcome.all_inside);
  ASSERT_TRUE(fs::is_regular_file(dir_ / "index.html"));
  ASSERT_TRUE(fs::is_regular_file(dir_ / "report.csv"));
  const std::string html = slurp(dir_ / "index.html");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);

  // Every r in the page, at full precision, keyed by case and column.
  struct Shown {
    double r, r_w, inside;
  };
  std::map<std::pair<std::string, std::string>, Shown> shown;
  const std::regex row(
      R"re(data-case="([^"]+)" data-column="([^"]+)" data-r="([^"]+)" data-r-w="([^"]+)" data-inside="([^"]+)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), row); it != std::sregex_iterator();
       ++it) {
    const auto number = [&](int i) { return std::strtod((*it)[i].str().c_str(), nullptr); };
    shown[{(*it)[1].str(), (*it)[2].str()}] = {number(3), number(4), number(5)};
  }
  std::size_t expected = 0;
  for (const std::string id : {"atmos_01", "atmos_02"}) {
    simulator::Scenario c = runner::load_case(id);
    const auto direct = runner::validate_case(c);
    EXPECT_TRUE(direct.inside());
    for (const auto& col : direct.columns) {
      ++expected;
      const auto found = shown.find({id, col.column});
      ASSERT_NE(found, shown.end()) << id << " " << col.column;
      EXPECT_DOUBLE_EQ(found->second.r, col.r) << id << " " << col.column;
      EXPECT_DOUBLE_EQ(found->second.r_w, col.r_w) << id << " " << col.column;
      EXPECT_DOUBLE_EQ(found->second.inside, col.inside_fraction) << id << " " << col.column;
    }
    EXPECT_NE(html.find("id=\"" + id + "\""), std::string::npos);
  }
  EXPECT_EQ(shown.size(), expected);
  const std::string csv = slurp(dir_ / "report.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), expected + 1);

  if (!gnuplot.available()) GTEST_SKIP() << "no gnuplot here: plots not checked";
  EXPECT_TRUE(outcome.plot_messages.empty()) << outcome.plot_messages.front();
  for (const std::string id : {"atmos_01", "atmos_02"}) {
    for (const char* group : {"altitude", "latlon", "euler", "rates", "airspeed"}) {
      const fs::path png = dir_ / "img" / (id + "_" + group + ".png");
      ASSERT_TRUE(fs::is_regular_file(png)) << png;
      EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
    }
  }
  EXPECT_NE(html.find("src=\"data:image/png;base64,iVBOR"), std::string::npos);
  for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
  }
}

TEST_F(Report, WithoutGnuplotTheTablesAreStillWritten) {
  ::setenv("GNOMON_GNUPLOT", "/nonexistent/gnuplot", 1);
  const Gnuplot gnuplot;
  EXPECT_FALSE(gnuplot.available());
  const auto outcome = write_validation_report(options({"atmos_01"}), gnuplot);
  EXPECT_TRUE(outcome.all_inside);
  ASSERT_EQ(outcome.plot_messages.size(), 1u);
  EXPECT_EQ(outcome.plot_messages[0], kGnuplotMissing);
  const std::string html = slurp(dir_ / "index.html");
  EXPECT_NE(html.find(kGnuplotMissing), std::string::npos);
  EXPECT_NE(html.find("data-column=\"altitudeMsl_ft\""), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "img"));
}

TEST_F(Report, ACaseThatFailsIsReportedAndFailsTheVerdict) {
  ::setenv("GNOMON_GNUPLOT", "/nonexistent/gnuplot", 1);
  const auto outcome = write_validation_report(options({"atmos_01", "no_such_case"}), Gnuplot());
  ASSERT_EQ(outcome.cases.size(), 2u);
  EXPECT_FALSE(outcome.all_inside);
  EXPECT_FALSE(outcome.cases[1].ran);
  EXPECT_NE(slurp(dir_ / "index.html").find("FAILED"), std::string::npos);
}

// An example (no participants) gets its own section with plots and no verdict, and does not
// count towards the check cases' verdict.
TEST_F(Report, ExamplesArePlottedNotJudged) {
  const Gnuplot gnuplot;
  ReportOptions o = options({"atmos_01"});
  o.examples = {"moon_shot", "no_such_example"};
  const auto outcome = write_validation_report(o, gnuplot);
  EXPECT_TRUE(outcome.all_inside);
  ASSERT_EQ(outcome.examples.size(), 2u);
  EXPECT_TRUE(outcome.examples[0].ran);
  EXPECT_TRUE(outcome.examples[0].summary.result.stopped);
  EXPECT_FALSE(outcome.examples[1].ran);
  const std::string html = slurp(dir_ / "index.html");
  const auto section = html.find("<section id=\"examples\">");
  ASSERT_NE(section, std::string::npos);
  EXPECT_NE(html.find("moon_shot", section), std::string::npos);
  EXPECT_NE(html.find("stopped: ground impact", section), std::string::npos);
  if (!gnuplot.available()) GTEST_SKIP() << "no gnuplot here: plots not checked";
  for (const char* group : {"altitude", "airspeed", "track"}) {
    const fs::path png = dir_ / "img" / (std::string("moon_shot_") + group + ".png");
    ASSERT_TRUE(fs::is_regular_file(png)) << png;
    EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
  }
  EXPECT_NE(html.find("data:image/png;base64,", section), std::string::npos);
}

}  // namespace
}  // namespace gnomon::harness
