// The CSV tokenizer: fields with positions, quoting, line endings, comments, problems.
#include "gyropanel/model/csv.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace gyropanel::csv {
namespace {

std::vector<std::string> texts(const Record& r) {
  std::vector<std::string> out;
  for (const auto& f : r.fields) out.push_back(f.text);
  return out;
}

using Texts = std::vector<std::string>;

TEST(CsvParse, FieldsCarryLineAndColumn) {
  const Document doc = parse("a,bb,ccc\n1,22,333\n");
  ASSERT_EQ(doc.records.size(), 2u);
  EXPECT_TRUE(doc.problems.empty());
  EXPECT_EQ(texts(doc.records[0]), (Texts{"a", "bb", "ccc"}));
  EXPECT_EQ(texts(doc.records[1]), (Texts{"1", "22", "333"}));
  const Record& r = doc.records[1];
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.fields[0].start.column, 1);
  EXPECT_EQ(r.fields[1].start.column, 3);
  EXPECT_EQ(r.fields[2].start.column, 6);
  EXPECT_EQ(r.fields[2].start.line, 2);
  EXPECT_FALSE(r.fields[2].quoted);
}

TEST(CsvParse, LastLineWithoutLineBreak) {
  const Document doc = parse("a,b\n1,2");
  ASSERT_EQ(doc.records.size(), 2u);
  EXPECT_EQ(texts(doc.records[1]), (Texts{"1", "2"}));
}

TEST(CsvParse, TrailingCommaMakesAnEmptyLastField) {
  const Document doc = parse("a,b,\n");
  ASSERT_EQ(doc.records.size(), 1u);
  EXPECT_EQ(texts(doc.records[0]), (Texts{"a", "b", ""}));
  EXPECT_EQ(doc.records[0].fields[2].start.column, 5);
}

TEST(CsvParse, QuotedFieldsWithCommasEscapedQuotesAndLineBreaks) {
  const Document doc = parse("x,\"a, b\",\"say \"\"hi\"\"\",\"two\nlines\",y\nnext,1\n");
  ASSERT_EQ(doc.records.size(), 2u);
  EXPECT_TRUE(doc.problems.empty());
  const Record& r = doc.records[0];
  EXPECT_EQ(texts(r), (Texts{"x", "a, b", "say \"hi\"", "two\nlines", "y"}));
  EXPECT_TRUE(r.fields[1].quoted);
  EXPECT_EQ(r.fields[1].start.column, 3);  // the opening quote
  EXPECT_EQ(r.fields[4].start.line, 2);    // after the line break inside quotes
  EXPECT_EQ(r.fields[4].start.column, 8);
  EXPECT_EQ(doc.records[1].line, 3);
}

TEST(CsvParse, EmptyQuotedFieldIsARecord) {
  const Document doc = parse("\"\"\n");
  ASSERT_EQ(doc.records.size(), 1u);
  EXPECT_EQ(texts(doc.records[0]), (Texts{""}));
  EXPECT_TRUE(doc.records[0].fields[0].quoted);
}

TEST(CsvParse, SpacesAroundQuotedFieldsAreDroppedButKeptInUnquotedOnes) {
  const Document doc = parse("  \"a\"  , b ,c\n");
  ASSERT_EQ(doc.records.size(), 1u);
  EXPECT_TRUE(doc.problems.empty());
  EXPECT_EQ(texts(doc.records[0]), (Texts{"a", " b ", "c"}));
  EXPECT_EQ(doc.records[0].fields[0].start.column, 3);
  EXPECT_EQ(doc.records[0].fields[1].start.column, 9);
}

TEST(CsvParse, MixedLineEndingsCountLinesOnce) {
  const Document doc = parse("a\r\nb\nc\rd\r\n");
  ASSERT_EQ(doc.records.size(), 4u);
  EXPECT_EQ(doc.records[0].line, 1);
  EXPECT_EQ(doc.records[1].line, 2);
  EXPECT_EQ(doc.records[2].line, 3);
  EXPECT_EQ(doc.records[3].line, 4);
  EXPECT_EQ(doc.records[3].fields[0].text, "d");
  EXPECT_TRUE(doc.crlf);
  EXPECT_FALSE(parse("a\nb\r\n").crlf);
}

TEST(CsvParse, ByteOrderMarkIsSkippedAndNotCounted) {
  const Document doc = parse("\xEF\xBB\xBFname,x\n");
  EXPECT_TRUE(doc.has_bom);
  ASSERT_EQ(doc.records.size(), 1u);
  EXPECT_EQ(doc.records[0].fields[0].text, "name");
  EXPECT_EQ(doc.records[0].fields[1].start.column, 6);
  EXPECT_FALSE(parse("name\n").has_bom);
}

TEST(CsvParse, BlankLinesAndCommentsAreNotRecords) {
  const Document doc = parse("# top\n\n   \t\na,b\n  # indented\n1,#not a comment\n#last");
  ASSERT_EQ(doc.records.size(), 2u);
  EXPECT_EQ(doc.records[0].line, 4);
  EXPECT_EQ(doc.records[1].line, 6);
  EXPECT_EQ(doc.records[1].fields[1].text, "#not a comment");
  ASSERT_EQ(doc.comments.size(), 3u);
  EXPECT_EQ(doc.comments[0].line, 1);
  EXPECT_EQ(doc.comments[0].text, "# top");
  EXPECT_EQ(doc.comments[1].line, 5);
  EXPECT_EQ(doc.comments[1].text, "  # indented");
  EXPECT_EQ(doc.comments[2].line, 7);
  EXPECT_EQ(doc.comments[2].text, "#last");
}

TEST(CsvParse, ASettingLineQuotedAsOneFieldIsACommentKeptAsWritten) {
  const Document d = parse("\"#! origin_lon_deg = 7,25\",,,\na,b\n\"#! x = 1\",b\n");
  ASSERT_EQ(d.comments.size(), 1u);
  EXPECT_EQ(d.comments[0].line, 1);
  EXPECT_EQ(d.comments[0].text, "\"#! origin_lon_deg = 7,25\",,,");
  ASSERT_EQ(d.records.size(), 2u);  // with a cell after it, the quoted field is a record's
  EXPECT_EQ(d.records[1].fields[0].text, "#! x = 1");
  EXPECT_TRUE(d.problems.empty());
}

TEST(CsvParse, HashInsideAQuotedFieldSpanningLinesIsNotAComment) {
  const Document doc = parse("\"a\n# still a\",b\n");
  ASSERT_EQ(doc.records.size(), 1u);
  EXPECT_EQ(doc.records[0].fields[0].text, "a\n# still a");
  EXPECT_TRUE(doc.comments.empty());
}

TEST(CsvParse, ColumnsCountCharactersNotBytes) {
  const Document doc = parse("\xC3\xA9t\xC3\xA9,x\n");  // "été,x"
  ASSERT_EQ(doc.records.size(), 1u);
  EXPECT_EQ(doc.records[0].fields[1].start.column, 5);
}

TEST(CsvParse, QuoteInsideAnUnquotedFieldIsReportedOnceAndKept) {
  const Document doc = parse("ab\"c\"d,e\n");
  ASSERT_EQ(doc.problems.size(), 1u);
  EXPECT_EQ(doc.problems[0].at.line, 1);
  EXPECT_EQ(doc.problems[0].at.column, 3);
  EXPECT_EQ(doc.problems[0].message,
            "quote in the middle of an unquoted field; quote the whole field and write the "
            "quote as \"\"");
  EXPECT_EQ(texts(doc.records[0]), (Texts{"ab\"c\"d", "e"}));
}

TEST(CsvParse, TextAfterClosingQuoteIsReported) {
  const Document doc = parse("\"say \"hi\" now\",x\n");
  ASSERT_EQ(doc.problems.size(), 1u);
  EXPECT_EQ(doc.problems[0].at.column, 7);
  EXPECT_EQ(doc.problems[0].message,
            "text after the closing quote of a quoted field (a quote inside a quoted field is "
            "written as \"\")");
  ASSERT_EQ(doc.records.size(), 1u);
  EXPECT_EQ(doc.records[0].fields.size(), 2u);
}

TEST(CsvParse, UnterminatedQuoteIsReportedAndLaterLinesStillParse) {
  const Document doc = parse("a,b\n1,\"open\n2,3\n");
  ASSERT_EQ(doc.problems.size(), 1u);
  EXPECT_EQ(doc.problems[0].at.line, 2);
  EXPECT_EQ(doc.problems[0].at.column, 3);
  EXPECT_EQ(doc.problems[0].message, "unterminated quoted field (quote opened at line 2 col 3)");
  ASSERT_EQ(doc.records.size(), 3u);
  EXPECT_EQ(texts(doc.records[1]), (Texts{"1", "open"}));
  EXPECT_EQ(texts(doc.records[2]), (Texts{"2", "3"}));
  EXPECT_EQ(doc.records[2].line, 3);
}

TEST(CsvParse, ProblemListIsCappedButCounted) {
  std::string text;
  for (int i = 0; i < kMaxProblems + 50; ++i) text += "a\"b\n";
  const Document doc = parse(text);
  EXPECT_EQ(doc.problem_count, kMaxProblems + 50);
  EXPECT_EQ(doc.problems.size(), std::size_t(kMaxProblems));
  EXPECT_EQ(doc.records.size(), std::size_t(kMaxProblems + 50));
}

TEST(CsvParse, EmptyTextHasNothing) {
  const Document doc = parse("");
  EXPECT_TRUE(doc.records.empty());
  EXPECT_TRUE(doc.comments.empty());
  EXPECT_TRUE(doc.problems.empty());
}

TEST(CsvEscape, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(escape_field("plain"), "plain");
  EXPECT_EQ(escape_field(""), "");
  EXPECT_EQ(escape_field("a,b"), "\"a,b\"");
  EXPECT_EQ(escape_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(escape_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(escape_field("cr\r"), "\"cr\r\"");
  EXPECT_EQ(escape_field("#x"), "\"#x\"");
  EXPECT_EQ(escape_field(" x"), "\" x\"");
  EXPECT_EQ(escape_field("x\t"), "\"x\t\"");
  EXPECT_EQ(escape_field("a#b"), "a#b");
}

TEST(CsvEscape, WrittenRecordsParseBackIdentically) {
  const std::vector<Texts> rows = {{"#first", " padded ", "q\"uote", ""}, {"multi\r\nline", "a,b", "plain", "\t"}};
  std::string text;
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) text += ',';
      text += escape_field(row[i]);
    }
    text += "\r\n";
  }
  const Document doc = parse(text);
  EXPECT_TRUE(doc.problems.empty());
  EXPECT_TRUE(doc.comments.empty());
  ASSERT_EQ(doc.records.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(texts(doc.records[i]), rows[i]);
}

TEST(CsvPosition, MatchesTheParser) {
  const std::string text =
      "\xEF\xBB\xBF"
      "ab\r\n\xC3\xA9x\rz\ny";
  EXPECT_EQ(position_of(text, 3).line, 1);
  EXPECT_EQ(position_of(text, 3).column, 1);
  EXPECT_EQ(position_of(text, 4).column, 2);
  const Position x = position_of(text, text.find('x'));
  EXPECT_EQ(x.line, 2);
  EXPECT_EQ(x.column, 2);  // after one two-byte character
  const Position z = position_of(text, text.find('z'));
  EXPECT_EQ(z.line, 3);
  EXPECT_EQ(z.column, 1);
  const Position y = position_of(text, text.find('y'));
  EXPECT_EQ(y.line, 4);
  EXPECT_EQ(y.column, 1);
}

TEST(CsvPosition, ManyOffsetsInOnePassMatchOneAtATime) {
  // BOM, CR LF, lone CR, LF, two-, three- and four-byte characters, a break at the end.
  const std::string text =
      "\xEF\xBB\xBF"
      "a,b\r\n\xC3\xA9,\xE2\x82\xAC\rz\n\xF0\x9F\x98\x80y\r\n\r";
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i <= text.size() + 2; ++i) offsets.push_back(i);  // and past the end
  offsets.push_back(text.size() + 2);                                       // a repeated offset
  const std::vector<Position> all = positions_of(text, offsets);
  ASSERT_EQ(all.size(), offsets.size());
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const Position one = position_of(text, offsets[k]);
    EXPECT_EQ(all[k].line, one.line) << "offset " << offsets[k];
    EXPECT_EQ(all[k].column, one.column) << "offset " << offsets[k];
  }
  EXPECT_EQ(all.back().line, 6);  // CR LF, CR, LF, CR LF and the last CR each broke a line
  EXPECT_EQ(all.back().column, 1);
  const Position y = all[text.find('y')];
  EXPECT_EQ(y.line, 4);
  EXPECT_EQ(y.column, 2);  // after one four-byte character
  EXPECT_TRUE(positions_of(text, {}).empty());
}

}  // namespace
}  // namespace gyropanel::csv
