// The one way experiment binaries write result files: paths checked before
// any work starts, CSV and JSON escaping, files appended line by line (so an
// interrupted run keeps what it wrote), and one error code for every failed
// write (kDataLoss, naming the path and the system's reason).
//
//   absl::StatusOr<std::string> path = UserPath(flag);           // relative to `bazel run`'s cwd
//   if (absl::Status s = CheckWritable(*path); !s.ok()) return s;  // before the run
//   ReportFile out;  out.Open(*path);  out.Line(CsvRow({"a", "b"}));  out.Close();
#ifndef VAMRMP_IO_REPORT_WRITER_H_
#define VAMRMP_IO_REPORT_WRITER_H_

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace vamrmp {

// The status code of every failed write (cannot create, cannot write, cannot
// close): callers and scripts can tell an I/O failure from a bad flag.
inline constexpr absl::StatusCode kWriteFailedCode = absl::StatusCode::kDataLoss;

// A path as the user meant it: `bazel run` starts binaries in their runfiles
// tree, so a relative path is taken relative to BUILD_WORKING_DIRECTORY (the
// directory `bazel run` was typed in) when that is set. Empty stays empty.
std::string UserPath(const std::string& path);

// kDataLoss unless `path` can be created or overwritten: its directory exists
// and is writable, and the path is not a directory or a read-only file.
// Touches nothing.
absl::Status CheckWritable(const std::string& path);
// The same for a directory that files will be written into (it is created,
// with its parents, if missing).
absl::Status CheckWritableDirectory(const std::string& dir);

// The 64-bit FNV-1a hash of `text` as 16 hex digits: the identity that
// result files of one run (a sweep's shards, a benchmark's logs) carry.
std::string FingerprintHex(absl::string_view text);

// "a,b" -> "\"a,b\"": RFC 4180 quoting, only where a field needs it.
std::string CsvField(absl::string_view s);
std::string CsvRow(const std::vector<std::string>& fields);
// The body of a JSON string (no quotes added): ", \ and control characters escaped.
std::string JsonEscape(absl::string_view s);
// A JSON string literal: "\"" + JsonEscape(s) + "\"".
std::string JsonString(absl::string_view s);
// A JSON number; NaN and infinities (which JSON lacks) become null.
std::string JsonNumber(double v);

// One flat JSON object (string, number, true/false/null values; no nesting),
// as written one per line by the JSON Lines files of the experiments. Values
// are kept as text: strings unescaped, numbers and literals as written.
struct FlatJsonValue {
  enum class Type { kString, kNumber, kBool, kNull } type = Type::kNull;
  std::string text;  // the string, the number as written, "true"/"false", "null"
};
using FlatJsonObject = std::map<std::string, FlatJsonValue>;
// kInvalidArgument naming the column for anything else (nesting, a missing
// brace, a bad escape, trailing characters).
absl::StatusOr<FlatJsonObject> ParseFlatJsonObject(absl::string_view line);

// A file written line by line; every line is flushed, so an interrupted run
// leaves all complete lines behind. Errors name the path (kDataLoss).
class ReportFile {
 public:
  ReportFile() = default;
  ReportFile(const ReportFile&) = delete;
  ReportFile& operator=(const ReportFile&) = delete;
  ~ReportFile();

  // Truncates (or, with `append`, extends) `path`.
  absl::Status Open(const std::string& path, bool append = false);
  // Writes `text` and a newline, then flushes.
  absl::Status Line(absl::string_view text);
  absl::Status Close();
  bool is_open() const { return file_ != nullptr; }
  const std::string& path() const { return path_; }

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

// Writes `contents` to `path` in one go (through a temporary file renamed
// into place, so readers never see half a file).
absl::Status WriteWholeFile(const std::string& path, absl::string_view contents);

// Reads a whole file (kNotFound if it does not exist).
absl::StatusOr<std::string> ReadWholeFile(const std::string& path);

}  // namespace vamrmp

#endif  // VAMRMP_IO_REPORT_WRITER_H_
