#include "scenario/pcd.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "core/file.h"
#include "core/parse.h"

namespace si {
namespace {

// The one record layout accepted: six float32 values, then 4 bytes of padding (`_`).
constexpr std::array<const char*, 7> kFields = {"normal_x", "normal_y", "normal_z", "x", "y", "z", "_"};
constexpr std::size_t kFloatFields = 6;
constexpr std::size_t kRecordBytes = 28;

std::vector<std::string_view> SplitWords(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

struct Header {
  std::vector<std::string> fields;
  std::vector<long long> sizes;
  std::vector<std::string> types;
  std::vector<long long> counts;  // empty: COUNT was omitted, 1 per field (PCD v0.7)
  std::optional<long long> width, height, points;
  std::string data;             // "binary" or "ascii"
  std::size_t data_offset = 0;  // first byte after the DATA line
};

class PcdParser {
 public:
  PcdParser(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  std::vector<InterestPoint> Parse() {
    ReadHeader();
    CheckLayout();
    const std::size_t n = PointCount();
    return header_.data == "binary" ? ReadBinary(n) : ReadAscii(n);
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const { throw InputError(source_ + ": " + what); }
  [[noreturn]] void FailLine(std::size_t line, const std::string& what) const {
    Fail("line " + std::to_string(line) + ": " + what);
  }

  // Reads header lines up to and including DATA. Each key once; '#' lines are comments.
  void ReadHeader() {
    std::size_t offset = 0;
    std::size_t line_number = 0;
    while (offset < bytes_.size()) {
      const std::size_t end = std::min(bytes_.find('\n', offset), bytes_.size());
      std::string_view line = bytes_.substr(offset, end - offset);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++line_number;
      offset = std::min(end + 1, bytes_.size());
      if (line.empty() || line.front() == '#') continue;
      const auto words = SplitWords(line);
      if (words.empty()) continue;
      const std::string key(words.front());
      const std::vector<std::string_view> values(words.begin() + 1, words.end());
      if (!seen_.insert(key).second) FailLine(line_number, "header key " + key + " appears twice");
      if (key == "VERSION") {
        if (values.size() != 1 || (values[0] != "0.7" && values[0] != ".7")) {
          FailLine(line_number, "expected VERSION 0.7, got '" + std::string(line) + "'");
        }
      } else if (key == "FIELDS") {
        for (auto v : values) header_.fields.emplace_back(v);
      } else if (key == "SIZE") {
        header_.sizes = Integers(values, key, line_number);
      } else if (key == "TYPE") {
        for (auto v : values) header_.types.emplace_back(v);
      } else if (key == "COUNT") {
        header_.counts = Integers(values, key, line_number);
      } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
        const auto v = Integers(values, key, line_number);
        if (v.size() != 1) FailLine(line_number, "expected one integer after " + key);
        (key == "WIDTH" ? header_.width : key == "HEIGHT" ? header_.height : header_.points) = v[0];
      } else if (key == "VIEWPOINT") {
        // The sensor pose of the scan; it does not move the points, so only its form is checked.
        bool numbers = values.size() == 7;
        for (auto v : values) numbers = numbers && ParseFiniteDouble(v).has_value();
        if (!numbers) FailLine(line_number, "expected VIEWPOINT with 7 numbers");
      } else if (key == "DATA") {
        if (values.size() != 1 || (values[0] != "binary" && values[0] != "ascii")) {
          FailLine(line_number, "expected 'DATA binary' or 'DATA ascii', got '" + std::string(line) + "'");
        }
        header_.data = std::string(values[0]);
        header_.data_offset = offset;
        return;
      } else {
        FailLine(line_number, "unknown header key '" + key + "' (is this a PCD v0.7 file?)");
      }
    }
    Fail("no DATA line: the header is incomplete");
  }

  std::vector<long long> Integers(const std::vector<std::string_view>& values, const std::string& key,
                                  std::size_t line_number) const {
    std::vector<long long> out;
    for (auto v : values) {
      const auto n = ParseInteger(v);
      if (!n || *n < 0) FailLine(line_number, key + ": expected non-negative integers, got '" + std::string(v) + "'");
      out.push_back(*n);
    }
    return out;
  }

  void Require(const char* key) const {
    if (!seen_.contains(key)) Fail(std::string("header has no ") + key + " line");
  }

  // SIZE x COUNT == 4, without overflowing on absurd values.
  static bool FourBytes(long long size, long long count) {
    return size > 0 && size <= 4 && 4 % size == 0 && count == 4 / size;
  }

  // The fields must be exactly CARIC's: six float32 values and 4 padding bytes, kRecordBytes a record.
  void CheckLayout() const {
    for (const char* key : {"VERSION", "FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "POINTS"}) Require(key);
    const auto join = [](const std::vector<std::string>& v) {
      std::string s;
      for (const auto& w : v) s += (s.empty() ? "" : " ") + w;
      return s;
    };
    bool fields_ok = header_.fields.size() == kFields.size();
    for (std::size_t i = 0; fields_ok && i < kFields.size(); ++i) fields_ok = header_.fields[i] == kFields[i];
    if (!fields_ok) {
      Fail("FIELDS must be 'normal_x normal_y normal_z x y z _', got '" + join(header_.fields) + "'");
    }
    const auto check_count = [&](std::size_t got, const char* key) {
      if (got != kFields.size()) {
        Fail(std::string(key) + " has " + std::to_string(got) + " entries, FIELDS has " +
             std::to_string(kFields.size()));
      }
    };
    check_count(header_.sizes.size(), "SIZE");
    check_count(header_.types.size(), "TYPE");
    if (!header_.counts.empty()) check_count(header_.counts.size(), "COUNT");
    for (std::size_t i = 0; i < kFields.size(); ++i) {
      const long long count = header_.counts.empty() ? 1 : header_.counts[i];
      const std::string field = kFields[i];
      if (i < kFloatFields) {
        if (header_.sizes[i] != 4 || header_.types[i] != "F" || count != 1) {
          Fail("field " + field + " must be SIZE 4, TYPE F, COUNT 1 (float32), got SIZE " +
               std::to_string(header_.sizes[i]) + ", TYPE " + header_.types[i] + ", COUNT " + std::to_string(count));
        }
      } else if ((header_.types[i] != "U" && header_.types[i] != "F") || !FourBytes(header_.sizes[i], count)) {
        Fail("padding field _ must be 4 bytes of TYPE U or F (SIZE x COUNT = 4), got SIZE " +
             std::to_string(header_.sizes[i]) + ", TYPE " + header_.types[i] + ", COUNT " + std::to_string(count));
      }
    }
  }

  std::size_t PointCount() const {
    const long long width = *header_.width, height = *header_.height, points = *header_.points;
    if (height != 0 && width > std::numeric_limits<long long>::max() / height) {
      Fail("WIDTH " + std::to_string(width) + " x HEIGHT " + std::to_string(height) + " overflows");
    }
    if (width * height != points) {
      Fail("POINTS " + std::to_string(points) + " differs from WIDTH x HEIGHT = " + std::to_string(width) + " x " +
           std::to_string(height));
    }
    // Point ids are 32-bit record indices.
    if (points > static_cast<long long>(std::numeric_limits<std::uint32_t>::max())) {
      Fail("POINTS " + std::to_string(points) + " is more than the 2^32 - 1 points accepted");
    }
    return static_cast<std::size_t>(points);
  }

  static float FloatAt(std::string_view bytes, std::size_t offset) {
    std::uint32_t bits = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      bits |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[offset + k])) << (8 * k);
    }
    return std::bit_cast<float>(bits);  // PCD binary data is little-endian
  }

  // Checks one point's values; `where` says which record it is.
  void CheckPoint(const InterestPoint& p, const std::string& where) const {
    if (!p.normal_W.allFinite()) Fail(where + ": normal is not finite (NaN or Inf)");
    if (!p.position_m.allFinite()) Fail(where + ": position is not finite (NaN or Inf)");
    const double norm = p.normal_W.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
      std::ostringstream s;
      s << where << ": normal has length " << norm << ", expected a unit vector (within 1e-3)";
      Fail(s.str());
    }
  }

  std::vector<InterestPoint> ReadBinary(std::size_t n) const {
    const std::size_t begin = header_.data_offset;
    const std::size_t available = bytes_.size() - begin;
    if (n > available / kRecordBytes) {
      Fail("data is " + std::to_string(available) + " bytes from offset " + std::to_string(begin) + ", but POINTS " +
           std::to_string(n) + " needs " + std::to_string(n * kRecordBytes) +
           " (28 a point): the data ends at offset " + std::to_string(bytes_.size()) + " inside point " +
           std::to_string(available / kRecordBytes));
    }
    std::vector<InterestPoint> points(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = begin + i * kRecordBytes;
      std::array<double, kFloatFields> v{};
      for (std::size_t k = 0; k < kFloatFields; ++k) v[k] = static_cast<double>(FloatAt(bytes_, at + 4 * k));
      auto& p = points[i];
      p.id = static_cast<std::uint32_t>(i);
      p.normal_W = Vec3(v[0], v[1], v[2]);
      p.position_m = Vec3(v[3], v[4], v[5]);
      CheckPoint(p, "point " + std::to_string(i) + " (byte offset " + std::to_string(at) + ")");
    }
    // CARIC's files are zero-padded (to a 4 KiB multiple); anything else after the records is not ours.
    for (std::size_t at = begin + n * kRecordBytes; at < bytes_.size(); ++at) {
      if (bytes_[at] != '\0') {
        Fail("non-zero byte at offset " + std::to_string(at) + " after the " + std::to_string(n) +
             " records: only zero padding may follow them");
      }
    }
    return points;
  }

  // One line a point with one value per COUNT: the six floats, then the padding values.
  std::vector<InterestPoint> ReadAscii(std::size_t n) const {
    std::size_t per_line = 0;
    for (std::size_t i = 0; i < kFields.size(); ++i) {
      per_line += header_.counts.empty() ? 1 : static_cast<std::size_t>(header_.counts[i]);
    }
    std::vector<InterestPoint> points;
    std::size_t line_number = LineOf(header_.data_offset);
    std::size_t offset = header_.data_offset;
    while (offset < bytes_.size()) {
      const std::size_t end = std::min(bytes_.find('\n', offset), bytes_.size());
      const std::string_view line = Trim(bytes_.substr(offset, end - offset));
      offset = end + 1;
      ++line_number;
      if (line.empty()) continue;
      const std::string where =
          "line " + std::to_string(line_number) + " (point " + std::to_string(points.size()) + ")";
      if (points.size() == n) Fail(where + ": more point lines than POINTS " + std::to_string(n));
      const auto words = SplitWords(line);
      if (words.size() != per_line) {
        Fail(where + ": expected " + std::to_string(per_line) + " values, got " + std::to_string(words.size()));
      }
      std::array<double, kFloatFields> v{};
      for (std::size_t k = 0; k < kFloatFields; ++k) {
        const auto value = ParseFiniteDouble(words[k]);
        if (!value) {
          Fail(where + ": field " + kFields[k] + " is '" + std::string(words[k]) + "', expected a finite number");
        }
        // TYPE F: the value is a float32, as it would be in a binary file.
        v[k] = static_cast<double>(static_cast<float>(*value));
      }
      InterestPoint p;
      p.id = static_cast<std::uint32_t>(points.size());
      p.normal_W = Vec3(v[0], v[1], v[2]);
      p.position_m = Vec3(v[3], v[4], v[5]);
      CheckPoint(p, where);
      points.push_back(p);
    }
    if (points.size() != n) {
      Fail("the data has " + std::to_string(points.size()) + " point lines, POINTS says " + std::to_string(n));
    }
    return points;
  }

  // 1-based number of the line that ends just before `offset`.
  std::size_t LineOf(std::size_t offset) const {
    std::size_t lines = 0;
    for (std::size_t i = 0; i < offset; ++i) lines += bytes_[i] == '\n' ? 1 : 0;
    return lines;
  }

  std::string_view bytes_;
  const std::string& source_;
  Header header_;
  std::set<std::string> seen_;
};

}  // namespace

Expected<std::vector<InterestPoint>> ParseInterestPointsPcd(std::string_view bytes, const std::string& source) {
  return Capture([&] { return PcdParser(bytes, source).Parse(); });
}

Expected<std::vector<InterestPoint>> LoadInterestPointsPcd(const std::filesystem::path& path) {
  auto bytes = ReadFile(path);
  if (!bytes) return bytes.error();
  return ParseInterestPointsPcd(*bytes, path.string());
}

std::string EncodeInterestPointsPcd(const std::vector<InterestPoint>& points) {
  const std::string n = std::to_string(points.size());
  std::string out =
      "# .PCD v0.7 - Point Cloud Data file format\n"
      "VERSION 0.7\n"
      "FIELDS normal_x normal_y normal_z x y z _\n"
      "SIZE 4 4 4 4 4 4 4\n"
      "TYPE F F F F F F U\n"
      "COUNT 1 1 1 1 1 1 1\n"
      "WIDTH " +
      n +
      "\n"
      "HEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\n"
      "POINTS " +
      n +
      "\n"
      "DATA binary\n";
  out.reserve(out.size() + points.size() * kRecordBytes);
  const auto put = [&out](double value) {
    const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(value));
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xFFu));  // little-endian
  };
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) put(p.normal_W[k]);
    for (int k = 0; k < 3; ++k) put(p.position_m[k]);
    out.append(4, '\0');
  }
  return out;
}

}  // namespace si
