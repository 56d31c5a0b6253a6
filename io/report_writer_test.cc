#include "io/report_writer.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include "gtest/gtest.h"

namespace vamrmp {
namespace {

std::string Temp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

// A reference CSV reader for one row (RFC 4180), to check CsvRow against.
std::vector<std::string> ParseCsvRow(const std::string& row) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t k = 0; k < row.size(); ++k) {
    const char c = row[k];
    if (quoted) {
      if (c == '"' && k + 1 < row.size() && row[k + 1] == '"') {
        fields.back() += '"';
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

TEST(ReportWriterTest, CsvFieldsRoundTripThroughAReferenceReader) {
  std::mt19937 rng(3);
  const std::string alphabet = "ab,\"\n\r x";
  int quoted = 0, plain = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<std::string> fields(1 + rng() % 4);
    for (std::string& f : fields) {
      for (int k = rng() % 6; k > 0; --k) f += alphabet[rng() % alphabet.size()];
    }
    const std::string row = CsvRow(fields);
    EXPECT_EQ(ParseCsvRow(row), fields) << row;
    for (const std::string& f : fields) (CsvField(f) == f ? plain : quoted)++;
  }
  EXPECT_GT(quoted, 0);  // both kinds of field occurred
  EXPECT_GT(plain, 0);
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
}

TEST(ReportWriterTest, JsonStringsRoundTripThroughTheParser) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 500; ++trial) {
    std::string s;
    for (int k = rng() % 12; k > 0; --k) s += static_cast<char>(1 + rng() % 126);
    const std::string line = "{\"k\": " + JsonString(s) + ", \"n\": 1.5e-3, \"b\": true}";
    absl::StatusOr<FlatJsonObject> o = ParseFlatJsonObject(line);
    ASSERT_TRUE(o.ok()) << o.status() << " " << line;
    EXPECT_EQ(o->at("k").text, s);
    EXPECT_EQ(o->at("k").type, FlatJsonValue::Type::kString);
    EXPECT_EQ(o->at("n").type, FlatJsonValue::Type::kNumber);
    EXPECT_EQ(o->at("b").text, "true");
  }
  EXPECT_EQ(JsonNumber(NAN), "null");
  EXPECT_EQ(JsonNumber(0.25), "0.25");
}

TEST(ReportWriterTest, MalformedJsonNamesTheProblem) {
  for (const char* bad :
       {"", "{", "{\"a\": }", "{\"a\": 1,}", "{\"a\": [1]}", "{\"a\": {}}", "{\"a\": 1} x",
        "{\"a\": \"unterminated}", "{\"a\": 1, \"a\": 2}", "{\"a\": nope}", "{a: 1}"}) {
    absl::StatusOr<FlatJsonObject> o = ParseFlatJsonObject(bad);
    EXPECT_FALSE(o.ok()) << bad;
    if (!o.ok()) {
      EXPECT_EQ(o.status().code(), absl::StatusCode::kInvalidArgument);
      EXPECT_NE(o.status().message().find("column"), absl::string_view::npos);
    }
  }
  EXPECT_TRUE(ParseFlatJsonObject("{}").ok());
  EXPECT_TRUE(ParseFlatJsonObject(" {\"a\": null} ").ok());
}

TEST(ReportWriterTest, CheckWritableFindsBadPathsWithoutTouchingThem) {
  EXPECT_TRUE(CheckWritable(Temp("fresh.csv")).ok());
  EXPECT_NE(access(Temp("fresh.csv").c_str(), F_OK), 0) << "CheckWritable created the file";
  const absl::Status no_dir = CheckWritable(Temp("no/such/dir/out.csv"));
  EXPECT_EQ(no_dir.code(), kWriteFailedCode);
  EXPECT_NE(no_dir.message().find("no/such/dir"), absl::string_view::npos) << no_dir;
  EXPECT_EQ(CheckWritable(::testing::TempDir()).code(), kWriteFailedCode);  // a directory
  EXPECT_EQ(CheckWritable("").code(), kWriteFailedCode);
  if (geteuid() != 0) {  // root may write anything
    const std::string ro = Temp("read_only.csv");
    { std::ofstream(ro) << "x"; }
    chmod(ro.c_str(), 0444);
    EXPECT_EQ(CheckWritable(ro).code(), kWriteFailedCode);
  }
  const std::string dir = Temp("plots/a/b");
  EXPECT_TRUE(CheckWritableDirectory(dir).ok());
  struct stat st;
  EXPECT_EQ(stat(dir.c_str(), &st), 0);
  { std::ofstream(Temp("a_file")) << "x"; }
  EXPECT_EQ(CheckWritableDirectory(Temp("a_file")).code(), kWriteFailedCode);
}

TEST(ReportWriterTest, ReportFileKeepsEveryLineAndAppends) {
  const std::string path = Temp("lines.jsonl");
  {
    ReportFile f;
    ASSERT_TRUE(f.Open(path).ok());
    ASSERT_TRUE(f.Line("one").ok());
    ASSERT_TRUE(f.Line("two").ok());
    // Flushed: visible before Close.
    EXPECT_EQ(ReadWholeFile(path).value_or("(unreadable)"), "one\ntwo\n");
  }
  {
    ReportFile f;
    ASSERT_TRUE(f.Open(path, /*append=*/true).ok());
    ASSERT_TRUE(f.Line("three").ok());
    ASSERT_TRUE(f.Close().ok());
  }
  EXPECT_EQ(ReadWholeFile(path).value_or("(unreadable)"), "one\ntwo\nthree\n");
  ReportFile bad;
  EXPECT_EQ(bad.Open(Temp("missing/dir/x")).code(), kWriteFailedCode);
  EXPECT_EQ(bad.Line("x").code(), kWriteFailedCode);
  // A full device: the write error is reported, with the same code.
  if (access("/dev/full", W_OK) == 0) {
    ReportFile full;
    ASSERT_TRUE(full.Open("/dev/full").ok());
    EXPECT_EQ(full.Line(std::string(1 << 16, 'x')).code(), kWriteFailedCode);
  }
  EXPECT_TRUE(WriteWholeFile(Temp("whole.txt"), "a\nb\n").ok());
  EXPECT_EQ(ReadWholeFile(Temp("whole.txt")).value_or("(unreadable)"), "a\nb\n");
  EXPECT_EQ(WriteWholeFile(Temp("missing/dir/whole.txt"), "a").code(), kWriteFailedCode);
  EXPECT_EQ(ReadWholeFile(Temp("never_written")).status().code(), absl::StatusCode::kNotFound);
}

TEST(ReportWriterTest, UserPathIsRelativeToTheBazelRunDirectory) {
  unsetenv("BUILD_WORKING_DIRECTORY");
  EXPECT_EQ(UserPath("out.csv"), "out.csv");
  setenv("BUILD_WORKING_DIRECTORY", "/home/me/project", 1);
  EXPECT_EQ(UserPath("out.csv"), "/home/me/project/out.csv");
  EXPECT_EQ(UserPath("/abs/out.csv"), "/abs/out.csv");
  EXPECT_EQ(UserPath(""), "");
  unsetenv("BUILD_WORKING_DIRECTORY");
}

TEST(ReportWriterTest, FingerprintIsFnv1a64) {
  // The published FNV-1a test vectors.
  EXPECT_EQ(FingerprintHex(""), "cbf29ce484222325");
  EXPECT_EQ(FingerprintHex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(FingerprintHex("foobar"), "85944171f73967e8");
}

}  // namespace
}  // namespace vamrmp
