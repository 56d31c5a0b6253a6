#include "experiments/markdown_table.h"

#include <stdexcept>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

TEST(MarkdownTableTest, AlignsColumns) {
  MarkdownTable t({"a", "long header"});
  t.AddRow({"12345", "x"});
  EXPECT_EQ(t.ToString(),
            "| a     | long header |\n"
            "|-------|-------------|\n"
            "| 12345 | x           |\n");
  EXPECT_EQ(t.rows(), 1u);
}

TEST(MarkdownTableTest, RejectsRowsOfTheWrongWidth) {
  MarkdownTable t({"a", "b"});
  try {
    t.AddRow({"1"});
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "MarkdownTable row has 1 cells, the header has 2");
  }
}

}  // namespace
}  // namespace vamrmp
