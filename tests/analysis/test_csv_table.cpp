// The CSV reader of the analysis (analysis/csv_table.hpp): columns by name,
// and a bad input names its file and line.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "analysis/csv_table.hpp"

using namespace bubblebed;

TEST(CsvTable, ReadCsvReportsTheFileAndLine) {
  std::istringstream good("a, b\n1,2\n\n3,4\n");
  const CsvTable t = read_csv(good, "good.csv");
  ASSERT_NE(t.find("b"), nullptr);
  EXPECT_EQ(t.find("b")->size(), 2u);
  EXPECT_EQ(t.find("c"), nullptr);
  const std::pair<const char*, const char*> bad[] = {
      {"a,b\n1,2\n3\n", "bad.csv:3:"}, {"a,b\n1,x\n", "bad.csv:2: column b"},
      {"a,b\n", "no data rows"}, {"", "empty file"}};
  for (const auto& [text, message] : bad) {
    std::istringstream in(text);
    try {
      read_csv(in, "bad.csv");
      ADD_FAILURE() << "no error for '" << text << "'";
    } catch (const AnalysisError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

