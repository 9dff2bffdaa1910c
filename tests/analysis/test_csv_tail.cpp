// A CSV file followed as it grows (analysis/csv_tail.hpp): each read takes
// the whole rows added since the last, a row being written waits for its
// end, a row cut short is skipped, and the columns come by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/csv_table.hpp"
#include "analysis/csv_tail.hpp"

using namespace bubblebed;

namespace {

void append(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::app) << text;
}

}  // namespace

TEST(CsvTail, ReadsTheWholeRowsAddedSinceTheLastReadByName) {
  const std::string path = "csv_tail.csv";
  std::remove(path.c_str());
  CsvTail tail(path, {"c", "a"});
  std::vector<std::vector<double>> columns;
  EXPECT_EQ(tail.read(columns), 0u);  // no file yet
  append(path, "a,b,c\n1,2,3\n4,5,");  // the second row half written
  EXPECT_EQ(tail.read(columns), 1u);
  // its end, a row cut short, a field not a number (unread, then read)
  append(path, "6\n7,8\n9,x,10\n11,12,y\n");
  EXPECT_EQ(tail.read(columns), 3u);
  EXPECT_EQ(tail.read(columns), 0u);
  ASSERT_EQ(columns.size(), 2u);
  ASSERT_EQ(columns[0].size(), 4u);
  EXPECT_EQ(columns[0][2], 10);                             // c
  EXPECT_TRUE(std::isnan(columns[0][3])) << "a field of c not a number reads as NaN";
  EXPECT_EQ(columns[1], (std::vector<double>{1, 4, 9, 11}));  // a
}

TEST(CsvTail, AMissingColumnNamesTheFileAndTheColumn) {
  const std::string path = "csv_tail_columns.csv";
  std::ofstream(path) << "t_s,pressure_45mm_Pa\n0,1\n";
  CsvTail tail(path, {"t_s", "pressure_60mm_Pa"});
  std::vector<std::vector<double>> columns;
  try {
    tail.read(columns);
    ADD_FAILURE() << "no error for a missing column";
  } catch (const AnalysisError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": no column pressure_60mm_Pa");
  }
}
