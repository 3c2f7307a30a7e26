// The CSV row limit, apart from the other limits because it has to read 10 million rows.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "validation/table.hpp"

TEST(CsvLimits, MoreThan10MillionRowsIsRefused) {
  // One file per process: two suites on one machine (two clones) must not share it.
  const auto path = (std::filesystem::temp_directory_path() /
                     ("gnomon-csv-rows-" + std::to_string(::getpid()) + ".csv"))
                        .string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::string chunk;
  for (int i = 0; i < 100'000; ++i) chunk += "0\n";
  std::fputs("t\n", f);
  for (int i = 0; i < 100; ++i) std::fwrite(chunk.data(), 1, chunk.size(), f);
  std::fputs("1\n", f);  // row 10,000,001
  ASSERT_EQ(std::fclose(f), 0);
  std::string msg;
  try {
    gnomon::validation::read_csv(path);
  } catch (const gnomon::validation::ValidationError& e) {
    msg = e.what();
  }
  std::remove(path.c_str());
  EXPECT_EQ(msg, path + ":10000002: more than 10000000 data rows, the limit for a trajectory");
}
