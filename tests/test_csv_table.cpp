// The one CSV table reader: remarks and blank lines skipped, cells trimmed, errors at file:line.
#include <gtest/gtest.h>

#include <functional>

#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "scratch_folder.hpp"

namespace spreadsim {
namespace {

class CsvTableTest : public test::ScratchFolderTest {};

std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(CsvTableTest, ReadsRowsAndColumnsSkippingRemarks) {
  const auto file =
      write("t.csv", "# a remark\nname, value\n\nalpha, 1.5\n# another\nbeta,-2e-3\n");
  const CsvTable table = CsvTable::read(file);
  ASSERT_EQ(table.row_count(), 2u);
  EXPECT_TRUE(table.has_column("value"));
  EXPECT_FALSE(table.has_column("nope"));
  EXPECT_EQ(table.texts("name"), (std::vector<std::string>{"alpha", "beta"}));
  EXPECT_EQ(table.numbers("value"), (std::vector<double>{1.5, -2e-3}));
  EXPECT_EQ(table.rows()[1].line, 6);
  EXPECT_EQ(table.where(1), file.string() + ":6");
}

TEST_F(CsvTableTest, AByteOrderMarkIsNoPartOfTheFirstColumnName) {
  const auto file = write("bom.csv", "\xEF\xBB\xBFid,x\n7,0.5\n");
  const CsvTable table = CsvTable::read(file);
  EXPECT_EQ(table.numbers("id"), (std::vector<double>{7.0}));
  const auto late = write("late.csv",
                          "id,x\n\xEF\xBB\xBF"
                          "7,0.5\n");  // only the file's first bytes are a mark
  EXPECT_NE(message_of([&] { CsvTable::read(late).numbers("id"); }).find("late.csv:2"),
            std::string::npos);
}

TEST_F(CsvTableTest, ErrorsNameTheFileLineAndColumn) {
  const auto bad_width = write("w.csv", "a,b\n1,2\n3\n");
  EXPECT_NE(message_of([&] { CsvTable::read(bad_width); }).find("w.csv:3"), std::string::npos);
  const auto bad_number = write("n.csv", "a,b\n1,2\n3,x4\n");
  const std::string text = message_of([&] { CsvTable::read(bad_number).numbers("b"); });
  EXPECT_NE(text.find("n.csv:3"), std::string::npos) << text;
  EXPECT_NE(text.find("'b'"), std::string::npos) << text;
  EXPECT_NE(message_of([&] { CsvTable::read(bad_number).numbers("c"); }).find("missing column 'c'"),
            std::string::npos);
  EXPECT_NE(message_of([&] { CsvTable::read(dir_ / "absent.csv"); }).find("cannot open"),
            std::string::npos);
  EXPECT_NE(
      message_of([&] { CsvTable::read(write("e.csv", "# only remarks\n")); }).find("no header"),
      std::string::npos);
}

}  // namespace
}  // namespace spreadsim
