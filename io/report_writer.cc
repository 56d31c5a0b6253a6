#include "io/report_writer.h"

#include <cstdint>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace vamrmp {
namespace {

absl::Status WriteError(const std::string& path, const std::string& what) {
  return absl::Status(kWriteFailedCode, absl::StrFormat("cannot write '%s': %s", path, what));
}

std::string Errno() { return std::strerror(errno); }

std::string Parent(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

bool IsDirectory(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

std::string FingerprintHex(absl::string_view text) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return absl::StrFormat("%016x", h);
}

std::string UserPath(const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  const char* cwd = std::getenv("BUILD_WORKING_DIRECTORY");
  if (cwd == nullptr || *cwd == '\0') return path;
  return absl::StrCat(cwd, "/", path);
}

absl::Status CheckWritable(const std::string& path) {
  if (path.empty()) return WriteError(path, "empty path");
  if (IsDirectory(path)) return WriteError(path, "it is a directory");
  const std::string dir = Parent(path);
  if (!IsDirectory(dir)) return WriteError(path, absl::StrFormat("no directory '%s'", dir));
  if (::access(path.c_str(), F_OK) == 0) {
    if (::access(path.c_str(), W_OK) != 0) return WriteError(path, Errno());
  } else if (::access(dir.c_str(), W_OK) != 0) {
    return WriteError(path, absl::StrFormat("directory '%s': %s", dir, Errno()));
  }
  return absl::OkStatus();
}

absl::Status CheckWritableDirectory(const std::string& dir) {
  if (dir.empty()) return WriteError(dir, "empty directory name");
  // mkdir -p, one component at a time.
  for (std::size_t k = 1; k <= dir.size(); ++k) {
    if (k < dir.size() && dir[k] != '/') continue;
    const std::string prefix = dir.substr(0, k);
    if (IsDirectory(prefix)) continue;
    if (::mkdir(prefix.c_str(), 0777) != 0 && errno != EEXIST) {
      return WriteError(dir, absl::StrFormat("cannot create '%s': %s", prefix, Errno()));
    }
  }
  if (!IsDirectory(dir)) return WriteError(dir, "not a directory");
  if (::access(dir.c_str(), W_OK) != 0) return WriteError(dir, Errno());
  return absl::OkStatus();
}

std::string CsvField(absl::string_view s) {
  if (s.find_first_of(",\"\r\n") == absl::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvRow(const std::vector<std::string>& fields) {
  std::string row;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k) row += ',';
    row += CsvField(fields[k]);
  }
  return row;
}

std::string JsonEscape(absl::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += absl::StrFormat("\\u%04x", static_cast<int>(c));
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string JsonString(absl::string_view s) { return absl::StrCat("\"", JsonEscape(s), "\""); }

std::string JsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  return absl::StrFormat("%.9g", v);
}

absl::StatusOr<FlatJsonObject> ParseFlatJsonObject(absl::string_view line) {
  std::size_t k = 0;
  auto fail = [&](const std::string& what) {
    return absl::InvalidArgumentError(
        absl::StrFormat("malformed JSON at column %d: %s", k + 1, what));
  };
  auto skip_space = [&] {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
  };
  // A string starting at line[k] == '"'.
  auto parse_string = [&](std::string* out) -> bool {
    ++k;
    while (k < line.size() && line[k] != '"') {
      if (line[k] != '\\') {
        *out += line[k++];
        continue;
      }
      if (++k >= line.size()) return false;
      const char e = line[k++];
      switch (e) {
        case '"':
        case '\\':
        case '/':
          *out += e;
          break;
        case 'n':
          *out += '\n';
          break;
        case 't':
          *out += '\t';
          break;
        case 'r':
          *out += '\r';
          break;
        case 'b':
          *out += '\b';
          break;
        case 'f':
          *out += '\f';
          break;
        case 'u': {
          if (k + 4 > line.size()) return false;
          unsigned code = 0;
          for (int d = 0; d < 4; ++d) {
            const char h = line[k++];
            code <<= 4;
            if (h >= '0' && h <= '9')
              code |= h - '0';
            else if (h >= 'a' && h <= 'f')
              code |= h - 'a' + 10;
            else if (h >= 'A' && h <= 'F')
              code |= h - 'A' + 10;
            else
              return false;
          }
          // Our writers escape only control characters this way; keep
          // anything else as UTF-8.
          if (code < 0x80) {
            *out += static_cast<char>(code);
          } else if (code < 0x800) {
            *out += static_cast<char>(0xC0 | (code >> 6));
            *out += static_cast<char>(0x80 | (code & 0x3F));
          } else {
            *out += static_cast<char>(0xE0 | (code >> 12));
            *out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            *out += static_cast<char>(0x80 | (code & 0x3F));
          }
          break;
        }
        default:
          return false;
      }
    }
    if (k >= line.size()) return false;
    ++k;  // closing quote
    return true;
  };
  FlatJsonObject object;
  skip_space();
  if (k >= line.size() || line[k] != '{') return fail("expected '{'");
  ++k;
  skip_space();
  if (k < line.size() && line[k] == '}') {
    ++k;
  } else {
    while (true) {
      skip_space();
      if (k >= line.size() || line[k] != '"') return fail("expected a key");
      std::string key;
      if (!parse_string(&key)) return fail("bad key string");
      skip_space();
      if (k >= line.size() || line[k] != ':') return fail("expected ':'");
      ++k;
      skip_space();
      if (k >= line.size()) return fail("expected a value");
      FlatJsonValue v;
      if (line[k] == '"') {
        v.type = FlatJsonValue::Type::kString;
        if (!parse_string(&v.text)) return fail("bad string value of '" + key + "'");
      } else if (line[k] == '{' || line[k] == '[') {
        return fail("nested value of '" + key + "' (only flat objects are read)");
      } else {
        const std::size_t begin = k;
        while (k < line.size() && line[k] != ',' && line[k] != '}' && line[k] != ' ') ++k;
        v.text = std::string(line.substr(begin, k - begin));
        if (v.text == "true" || v.text == "false") {
          v.type = FlatJsonValue::Type::kBool;
        } else if (v.text == "null") {
          v.type = FlatJsonValue::Type::kNull;
        } else {
          char* end = nullptr;
          (void)std::strtod(v.text.c_str(), &end);
          if (v.text.empty() || end != v.text.c_str() + v.text.size()) {
            return fail("bad value '" + v.text + "' of '" + key + "'");
          }
          v.type = FlatJsonValue::Type::kNumber;
        }
      }
      if (!object.emplace(key, std::move(v)).second) return fail("duplicate key '" + key + "'");
      skip_space();
      if (k < line.size() && line[k] == ',') {
        ++k;
        continue;
      }
      if (k < line.size() && line[k] == '}') {
        ++k;
        break;
      }
      return fail("expected ',' or '}'");
    }
  }
  skip_space();
  if (k != line.size()) return fail("trailing characters");
  return object;
}

ReportFile::~ReportFile() {
  if (file_ != nullptr) std::fclose(file_);
}

absl::Status ReportFile::Open(const std::string& path, bool append) {
  if (file_ != nullptr) (void)Close();
  path_ = path;
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (file_ == nullptr) return WriteError(path, Errno());
  return absl::OkStatus();
}

absl::Status ReportFile::Line(absl::string_view text) {
  if (file_ == nullptr) return WriteError(path_, "not open");
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() ||
      std::fputc('\n', file_) == EOF || std::fflush(file_) != 0) {
    return WriteError(path_, Errno());
  }
  return absl::OkStatus();
}

absl::Status ReportFile::Close() {
  if (file_ == nullptr) return absl::OkStatus();
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) return WriteError(path_, Errno());
  return absl::OkStatus();
}

absl::Status WriteWholeFile(const std::string& path, absl::string_view contents) {
  const std::string tmp = absl::StrCat(path, ".tmp.", ::getpid());
  {
    ReportFile f;
    if (absl::Status s = f.Open(tmp); !s.ok()) return WriteError(path, std::string(s.message()));
    absl::Status s = contents.empty() || contents.back() != '\n'
                         ? f.Line(contents)
                         : f.Line(contents.substr(0, contents.size() - 1));
    if (s.ok()) s = f.Close();
    if (!s.ok()) {
      std::remove(tmp.c_str());
      return WriteError(path, std::string(s.message()));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = Errno();
    std::remove(tmp.c_str());
    return WriteError(path, why);
  }
  return absl::OkStatus();
}

absl::StatusOr<std::string> ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrFormat("cannot read '%s'", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace vamrmp
