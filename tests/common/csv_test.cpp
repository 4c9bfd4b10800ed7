// CSV records as RFC 4180 writes them.
#include "common/csv.h"

#include <gtest/gtest.h>

using namespace phonoscope::common;

TEST(Csv, QuotedFieldsHoldCommasLineBreaksAndQuotes) {
  const auto records = csvRecords("a,b\n\"x, y\",\"say \"\"hi\"\"\nnow\"\r\n\n  c , d \n", "t.csv");
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].fields, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(records[1].fields, (std::vector<std::string>{"x, y", "say \"hi\"\nnow"}));
  EXPECT_EQ(records[1].line, 2);
  EXPECT_EQ(records[2].fields, (std::vector<std::string>{"c", "d"}));  // unquoted: trimmed
  EXPECT_EQ(records[2].line, 5);
}

TEST(Csv, LineNumbersStartWhereAsked) {
  const auto records = csvRecords("\xEF\xBB\xBFh\n1\n", "t.csv", 4);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].fields[0], "h");  // the byte order mark skipped
  EXPECT_EQ(records[1].line, 5);
}

TEST(Csv, AnOpenQuoteNamesItsLine) {
  try {
    csvRecords("a\n\"never closed\n", "t.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "t.csv:2: quote never closed");
  }
}

TEST(Csv, CellsAreQuotedWhereNeeded) {
  EXPECT_EQ(csvCell("plain"), "plain");
  EXPECT_EQ(csvCell("a,b"), "\"a,b\"");
  EXPECT_EQ(csvCell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvRecords(csvCell("x,\"y\"\nz") + "\n", "t")[0].fields[0], "x,\"y\"\nz");
}
