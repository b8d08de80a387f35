// The PCD interest-point format: CARIC's binary layout, its header checks and the error contract.

#include "scenario/pcd.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "test_util.h"

namespace si {
namespace {

// True if `text` contains `part`; the message shows both.
::testing::AssertionResult HasPart(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// A header as CARIC's files have it (the `_` padding as 4 one-byte unsigned values).
std::string Header(std::size_t points) {
  const std::string n = std::to_string(points);
  return "# .PCD v0.7 - Point Cloud Data file format\n"
         "VERSION 0.7\n"
         "FIELDS normal_x normal_y normal_z x y z _\n"
         "SIZE 4 4 4 4 4 4 1\n"
         "TYPE F F F F F F U\n"
         "COUNT 1 1 1 1 1 1 4\n"
         "WIDTH " +
         n +
         "\n"
         "HEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\n"
         "POINTS " +
         n +
         "\n"
         "DATA binary\n";
}

// Replaces the one occurrence of `from` in `text`.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void PutFloat(std::string& out, float value) {
  const auto bits = std::bit_cast<std::uint32_t>(value);
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xFFu));
}

// One 28-byte record: normal, position, 4 padding bytes.
std::string Record(float nx, float ny, float nz, float x, float y, float z, char padding = '\0') {
  std::string out;
  for (float v : {nx, ny, nz, x, y, z}) PutFloat(out, v);
  out.append(4, padding);
  return out;
}

// Three valid records.
std::string ThreeRecords() {
  return Record(1, 0, 0, 1.5f, -2.25f, 3) + Record(0, 0.6f, 0.8f, -10, 20.125f, 0.5f) + Record(0, 0, -1, 100, 200, 300);
}

std::string ErrorOf(std::string_view bytes) {
  const auto result = ParseInterestPointsPcd(bytes, "test.pcd");
  if (result.ok()) return "(no error)";
  return result.error().message;
}

TEST(PcdParse, ReadsCaricLayout) {
  const auto points = ParseInterestPointsPcd(Header(3) + ThreeRecords(), "test.pcd");
  ASSERT_TRUE(points.ok()) << points.error().message;
  ASSERT_EQ(points->size(), 3u);
  EXPECT_EQ((*points)[0].id, 0u);
  EXPECT_EQ((*points)[1].id, 1u);
  EXPECT_EQ((*points)[2].id, 2u);
  EXPECT_EQ((*points)[0].position_m, Vec3(1.5, -2.25, 3.0));
  EXPECT_EQ((*points)[0].normal_W, Vec3(1.0, 0.0, 0.0));
  EXPECT_EQ((*points)[1].normal_W, Vec3(0.0, static_cast<double>(0.6f), static_cast<double>(0.8f)));
  EXPECT_EQ((*points)[2].position_m, Vec3(100.0, 200.0, 300.0));
}

TEST(PcdParse, AcceptsZeroPaddingToFourKiB) {
  std::string bytes = Header(3) + ThreeRecords();
  bytes.resize(4096, '\0');
  const auto points = ParseInterestPointsPcd(bytes, "test.pcd");
  ASSERT_TRUE(points.ok()) << points.error().message;
  EXPECT_EQ(points->size(), 3u);
}

TEST(PcdParse, AcceptsPaddingFieldAsOneFloatOrFourBytes) {
  const std::string as_float = Replace(Replace(Replace(Header(3), "SIZE 4 4 4 4 4 4 1", "SIZE 4 4 4 4 4 4 4"),
                                               "TYPE F F F F F F U", "TYPE F F F F F F F"),
                                       "COUNT 1 1 1 1 1 1 4", "COUNT 1 1 1 1 1 1 1");
  EXPECT_TRUE(ParseInterestPointsPcd(as_float + ThreeRecords(), "test.pcd").ok()) << ErrorOf(as_float + ThreeRecords());
  const std::string as_uint = Replace(as_float, "TYPE F F F F F F F", "TYPE F F F F F F U");
  EXPECT_TRUE(ParseInterestPointsPcd(as_uint + ThreeRecords(), "test.pcd").ok());
  // COUNT is optional in PCD v0.7 (1 per field): fine when `_` is one 4-byte value.
  const std::string no_count = Replace(as_float, "COUNT 1 1 1 1 1 1 1\n", "");
  EXPECT_TRUE(ParseInterestPointsPcd(no_count + ThreeRecords(), "test.pcd").ok()) << ErrorOf(no_count + ThreeRecords());
  // ... but not when `_` is declared with SIZE 1: then it would be 1 byte.
  const std::string no_count_bytes = Replace(Header(3), "COUNT 1 1 1 1 1 1 4\n", "");
  EXPECT_TRUE(HasPart(ErrorOf(no_count_bytes + ThreeRecords()), "padding field _"));
}

TEST(PcdParse, AcceptsCrLfHeaderAndPaddingContent) {
  std::string header = Header(1);
  std::string crlf;
  for (char c : header) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  // The padding bytes inside a record are not looked at.
  const auto points = ParseInterestPointsPcd(crlf + Record(0, 0, 1, 1, 2, 3, '\x7f'), "test.pcd");
  ASSERT_TRUE(points.ok()) << points.error().message;
  EXPECT_EQ((*points)[0].position_m, Vec3(1, 2, 3));
}

TEST(PcdParse, EmptyCloud) {
  const auto points = ParseInterestPointsPcd(Header(0), "test.pcd");
  ASSERT_TRUE(points.ok()) << points.error().message;
  EXPECT_TRUE(points->empty());
}

TEST(PcdEncode, RoundTripsFloatRepresentableValues) {
  std::vector<InterestPoint> points;
  for (std::uint32_t i = 0; i < 50; ++i) {
    InterestPoint p;
    p.id = i;
    const double a = 0.37 * i;
    const Vec3 n(std::cos(a) * std::sin(0.1 * i + 0.2), std::sin(a) * std::sin(0.1 * i + 0.2), std::cos(0.1 * i + 0.2));
    p.normal_W = n.cast<float>().cast<double>();
    p.position_m = Vec3(-3.1 * i, 17.03 + i, 1e-3 * i).cast<float>().cast<double>();
    points.push_back(p);
  }
  const std::string bytes = EncodeInterestPointsPcd(points);
  const auto parsed = ParseInterestPointsPcd(bytes, "encoded");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_EQ(*parsed, points);
  EXPECT_TRUE(HasPart(bytes, "FIELDS normal_x normal_y normal_z x y z _\n"));
  EXPECT_TRUE(HasPart(bytes, "POINTS 50\n"));
  EXPECT_TRUE(HasPart(bytes, "DATA binary\n"));
  // 28 bytes a record after the DATA line.
  const auto data = bytes.find("DATA binary\n") + std::string("DATA binary\n").size();
  EXPECT_EQ(bytes.size() - data, 50u * 28u);
}

TEST(PcdEncode, EmptyRoundTrip) {
  const auto parsed = ParseInterestPointsPcd(EncodeInterestPointsPcd({}), "encoded");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_TRUE(parsed->empty());
}

TEST(PcdLoad, ReadsFileAndNamesMissingOne) {
  testing::TempDir dir;
  const auto file = dir.Write("models/mbs/mbs_interest_points.pcd", Header(3) + ThreeRecords());
  const auto points = LoadInterestPointsPcd(file);
  ASSERT_TRUE(points.ok()) << points.error().message;
  EXPECT_EQ(points->size(), 3u);

  const auto missing = LoadInterestPointsPcd(dir / "nope.pcd");
  ASSERT_FALSE(missing.ok());
  EXPECT_TRUE(HasPart(missing.error().message, "nope.pcd"));

  const auto bad = dir.Write("bad.pcd", Replace(Header(3), "VERSION 0.7", "VERSION 0.5") + ThreeRecords());
  const auto error = LoadInterestPointsPcd(bad);
  ASSERT_FALSE(error.ok());
  EXPECT_TRUE(HasPart(error.error().message, bad.string()));
}

// Every header problem is an error naming the source and the line or key.
TEST(PcdHeader, RejectsWrongVersion) {
  const auto message = ErrorOf(Replace(Header(3), "VERSION 0.7", "VERSION 0.6") + ThreeRecords());
  EXPECT_TRUE(HasPart(message, "test.pcd"));
  EXPECT_TRUE(HasPart(message, "line 2"));
  EXPECT_TRUE(HasPart(message, "VERSION 0.7"));
}

TEST(PcdHeader, RejectsMissingKeys) {
  for (const std::string line : {"VERSION 0.7\n", "FIELDS normal_x normal_y normal_z x y z _\n", "SIZE 4 4 4 4 4 4 1\n",
                                 "TYPE F F F F F F U\n", "WIDTH 3\n", "HEIGHT 1\n", "POINTS 3\n"}) {
    const std::string key = line.substr(0, line.find(' '));
    EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), line, "") + ThreeRecords()), "no " + key + " line")) << key;
  }
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "DATA binary\n", "")), "no DATA line"));
  EXPECT_TRUE(HasPart(ErrorOf(""), "no DATA line"));
}

TEST(PcdHeader, RejectsOtherFields) {
  EXPECT_TRUE(
      HasPart(ErrorOf(Replace(Header(3), "normal_x normal_y normal_z x y z _", "x y z normal_x normal_y normal_z _") +
                      ThreeRecords()),
              "FIELDS must be 'normal_x normal_y normal_z x y z _'"));
  EXPECT_TRUE(
      HasPart(ErrorOf(Replace(Header(3), "normal_x normal_y normal_z x y z _", "normal_x normal_y normal_z x y z") +
                      ThreeRecords()),
              "FIELDS must be"));
}

TEST(PcdHeader, RejectsOtherSizesTypesAndCounts) {
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "SIZE 4 4 4 4 4 4 1", "SIZE 4 4 4 8 4 4 1") + ThreeRecords()),
                      "field x must be SIZE 4, TYPE F, COUNT 1"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "TYPE F F F F F F U", "TYPE F F F F F U U") + ThreeRecords()),
                      "field z must be"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "COUNT 1 1 1 1 1 1 4", "COUNT 2 1 1 1 1 1 4") + ThreeRecords()),
                      "field normal_x must be"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "COUNT 1 1 1 1 1 1 4", "COUNT 1 1 1 1 1 1 8") + ThreeRecords()),
                      "padding field _ must be 4 bytes"));
  // SIZE x COUNT would overflow 64 bits.
  EXPECT_TRUE(HasPart(
      ErrorOf(Replace(Header(3), "SIZE 4 4 4 4 4 4 1", "SIZE 4 4 4 4 4 4 4611686018427387904") + ThreeRecords()),
      "padding field _ must be 4 bytes"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "TYPE F F F F F F U", "TYPE F F F F F F I") + ThreeRecords()),
                      "padding field _"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "SIZE 4 4 4 4 4 4 1", "SIZE 4 4 4 4 4 4") + ThreeRecords()),
                      "SIZE has 6 entries, FIELDS has 7"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "COUNT 1 1 1 1 1 1 4", "COUNT 1 1 1 1 1 1 4 1") + ThreeRecords()),
                      "COUNT has 8 entries"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "SIZE 4 4 4 4 4 4 1", "SIZE 4 4 4 four 4 4 1") + ThreeRecords()),
                      "SIZE: expected non-negative integers, got 'four'"));
}

TEST(PcdHeader, RejectsInconsistentCounts) {
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "POINTS 3", "POINTS 2") + ThreeRecords()),
                      "POINTS 2 differs from WIDTH x HEIGHT = 3 x 1"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "HEIGHT 1", "HEIGHT 2") + ThreeRecords()), "differs from WIDTH"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "WIDTH 3", "WIDTH -3") + ThreeRecords()),
                      "WIDTH: expected non-negative integers"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "WIDTH 3", "WIDTH 3.0") + ThreeRecords()), "WIDTH"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "WIDTH 3", "WIDTH 3 1") + ThreeRecords()),
                      "expected one integer after WIDTH"));
}

TEST(PcdHeader, RejectsOtherDataEncodings) {
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "DATA binary", "DATA binary_compressed") + ThreeRecords()),
                      "expected 'DATA binary' or 'DATA ascii'"));
}

TEST(PcdHeader, RejectsUnknownAndDuplicateKeys) {
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "HEIGHT 1\n", "HEIGHT 1\nCOLOUR red\n") + ThreeRecords()),
                      "line 9: unknown header key 'COLOUR'"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "HEIGHT 1\n", "HEIGHT 1\nHEIGHT 1\n") + ThreeRecords()),
                      "header key HEIGHT appears twice"));
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "VIEWPOINT 0 0 0 1 0 0 0", "VIEWPOINT 0 0 0 1") + ThreeRecords()),
                      "VIEWPOINT with 7 numbers"));
  // Binary junk (an STL, say) is not a PCD header.
  EXPECT_TRUE(HasPart(ErrorOf(std::string("solid\x01\x02 junk\n", 14)), "unknown header key"));
}

TEST(PcdData, RejectsShortDataWithOffset) {
  const std::string header = Header(3);
  const std::string bytes = header + ThreeRecords().substr(0, 70);
  const auto message = ErrorOf(bytes);
  EXPECT_TRUE(HasPart(message, "test.pcd"));
  EXPECT_TRUE(HasPart(message, "needs 84"));
  EXPECT_TRUE(HasPart(message, "from offset " + std::to_string(header.size())));
  EXPECT_TRUE(HasPart(message, "ends at offset " + std::to_string(bytes.size()) + " inside point 2"));
}

TEST(PcdData, RejectsNonZeroTrailingBytes) {
  const std::string header = Header(3);
  std::string bytes = header + ThreeRecords();
  bytes.append(10, '\0');
  bytes.push_back('x');
  bytes.append(5, '\0');
  const auto at = header.size() + 84 + 10;
  EXPECT_TRUE(HasPart(ErrorOf(bytes), "non-zero byte at offset " + std::to_string(at) + " after the 3 records"));
  // An extra record that POINTS does not count is trailing garbage too.
  EXPECT_TRUE(HasPart(ErrorOf(header + ThreeRecords() + Record(0, 0, 1, 1, 1, 1)), "non-zero byte"));
}

TEST(PcdData, RejectsNonFiniteValuesNamingThePoint) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::string header = Header(3);
  const std::string two = Record(1, 0, 0, 0, 0, 0) + Record(0, 1, 0, 0, 0, 0);
  const auto at = std::to_string(header.size() + 56);
  EXPECT_TRUE(HasPart(ErrorOf(header + two + Record(0, 0, 1, 1, nan, 1)),
                      "point 2 (byte offset " + at + "): position is not finite"));
  EXPECT_TRUE(HasPart(ErrorOf(header + two + Record(0, 0, 1, 1, 1, -inf)), "point 2 (byte offset " + at + ")"));
  EXPECT_TRUE(HasPart(ErrorOf(header + two + Record(nan, 0, 1, 1, 1, 1)),
                      "point 2 (byte offset " + at + "): normal is not finite"));
  EXPECT_TRUE(HasPart(ErrorOf(header + two + Record(0, inf, 0, 1, 1, 1)), "normal is not finite"));
}

TEST(PcdData, RejectsNonUnitNormals) {
  const std::string header = Header(2);
  EXPECT_TRUE(HasPart(ErrorOf(header + Record(1, 0, 0, 0, 0, 0) + Record(0, 0, 0.99f, 0, 0, 0)),
                      "point 1 (byte offset " + std::to_string(header.size() + 28) + "): normal has length 0.99"));
  EXPECT_TRUE(HasPart(ErrorOf(header + Record(0, 0, 0, 0, 0, 0) + Record(0, 0, 1, 0, 0, 0)), "point 0 (byte offset"));
  // Within 1e-3 of unit length is fine (float32 normals written by other tools).
  EXPECT_TRUE(
      ParseInterestPointsPcd(header + Record(1.0005f, 0, 0, 0, 0, 0) + Record(0, 0, 0.9995f, 0, 0, 0), "t").ok());
}

TEST(PcdData, RejectsHugePointCountsWithoutAllocating) {
  const std::string records = ThreeRecords();
  // 2^32 - 1 points would be 120 GB: only the header check may run.
  const std::string max32 = std::to_string(std::numeric_limits<std::uint32_t>::max());
  EXPECT_TRUE(HasPart(
      ErrorOf(Replace(Replace(Header(3), "WIDTH 3", "WIDTH " + max32), "POINTS 3", "POINTS " + max32) + records),
      "but POINTS " + max32 + " needs"));
  const std::string big = "4294967296";
  EXPECT_TRUE(
      HasPart(ErrorOf(Replace(Replace(Header(3), "WIDTH 3", "WIDTH " + big), "POINTS 3", "POINTS " + big) + records),
              "more than the 2^32 - 1 points accepted"));
  const std::string max64 = std::to_string(std::numeric_limits<long long>::max());
  EXPECT_TRUE(HasPart(
      ErrorOf(Replace(Replace(Header(3), "WIDTH 3", "WIDTH " + max64), "POINTS 3", "POINTS " + max64) + records),
      "more than the 2^32 - 1 points"));
  // WIDTH x HEIGHT would overflow 64 bits.
  EXPECT_TRUE(
      HasPart(ErrorOf(Replace(Replace(Header(3), "WIDTH 3", "WIDTH " + max64), "HEIGHT 1", "HEIGHT 4") + records),
              "overflows"));
  // Beyond 64 bits.
  EXPECT_TRUE(HasPart(ErrorOf(Replace(Header(3), "POINTS 3", "POINTS 99999999999999999999999") + records),
                      "POINTS: expected non-negative integers"));
}

std::string AsciiHeader(std::size_t points) { return Replace(Header(points), "DATA binary", "DATA ascii"); }

TEST(PcdAscii, ReadsTheSameFields) {
  const std::string text = AsciiHeader(2) +
                           "1 0 0 1.5 -2.25 3 0 0 0 0\n"
                           "\n"
                           "0 0.6 0.8 -10 20.1 0.5 0 0 0 0\n";
  const auto points = ParseInterestPointsPcd(text, "ascii.pcd");
  ASSERT_TRUE(points.ok()) << points.error().message;
  ASSERT_EQ(points->size(), 2u);
  EXPECT_EQ((*points)[0].position_m, Vec3(1.5, -2.25, 3.0));
  EXPECT_EQ((*points)[1].id, 1u);
  // Values are float32 (TYPE F), as they would be in a binary file.
  EXPECT_EQ((*points)[1].position_m.y(), static_cast<double>(20.1f));
}

TEST(PcdAscii, RejectsBadLines) {
  // Line 12 is the first data line (11 header lines).
  EXPECT_TRUE(HasPart(ErrorOf(AsciiHeader(2) + "1 0 0 1 2 3 0 0 0 0\n0 0 1 1 2 3\n"),
                      "line 13 (point 1): expected 10 values, got 6"));
  EXPECT_TRUE(HasPart(ErrorOf(AsciiHeader(2) + "1 0 0 1 2 3 0 0 0 0\n0 0 1 nan 2 3 0 0 0 0\n"),
                      "line 13 (point 1): field x is 'nan', expected a finite number"));
  EXPECT_TRUE(HasPart(ErrorOf(AsciiHeader(2) + "1 0 0 1 2 3 0 0 0 0\n0 0 2 1 2 3 0 0 0 0\n"),
                      "line 13 (point 1): normal has length 2"));
  EXPECT_TRUE(HasPart(ErrorOf(AsciiHeader(2) + "1 0 0 1 2 3 0 0 0 0\n"), "the data has 1 point lines, POINTS says 2"));
  EXPECT_TRUE(HasPart(ErrorOf(AsciiHeader(1) + "1 0 0 1 2 3 0 0 0 0\n1 0 0 1 2 3 0 0 0 0\n"),
                      "more point lines than POINTS 1"));
}

}  // namespace
}  // namespace si
