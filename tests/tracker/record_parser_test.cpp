// The record parser against hand-written records (the example record of docs/tracker.md, "The parser", negative values
// that run into the previous field), every kind of damage, and random round trips through
// the encoder the simulator uses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "tracker/record_encoder.hpp"
#include "tracker/tracker.hpp"

using namespace pourlab::tracker;

namespace {

std::vector<Record> parse_all(RecordParser& p, std::string_view bytes) {
  p.push(bytes);
  std::vector<Record> out;
  while (auto r = p.next()) out.push_back(*r);
  return out;
}

std::vector<Record> parse_all(const RecordFormat& f, std::string_view bytes) {
  RecordParser p(f);
  return parse_all(p, bytes);
}

RecordFormat with_items(std::vector<int> items) {
  RecordFormat f = quaternion_ascii();
  f.items = std::move(items);
  return f;
}

// q and -q are the same rotation; the parser returns w >= 0.
double quaternion_distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

DevicePose random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-150, 150), az(-179.9, 179.9), el(-89.9, 89.9);
  DevicePose p;
  p.position_cm = {pos(rng), pos(rng), pos(rng)};
  p.euler_deg = {az(rng), el(rng), az(rng)};
  return p;
}

void expect_matches(const Record& r, const DevicePose& p, double position_tol, double q_tol) {
  EXPECT_NEAR(r.position[0], p.position_cm.x(), position_tol);
  EXPECT_NEAR(r.position[1], p.position_cm.y(), position_tol);
  EXPECT_NEAR(r.position[2], p.position_cm.z(), position_tol);
  const auto q = from_euler_deg(p.euler_deg.x(), p.euler_deg.y(), p.euler_deg.z());
  EXPECT_LT(quaternion_distance(r.attitude(), q), q_tol);
}

const std::string kExample = "01   28.57 -10.28  13.95-0.9713-0.0093 0.1473 0.1855 ";

}  // namespace

TEST(RecordFormat, LengthsMatchTheProtocol) {
  EXPECT_EQ(record_length(euler_ascii()), 47u);
  EXPECT_EQ(record_length(with_items({2, 11, 0})), 53u);
  EXPECT_EQ(record_length(quaternion_binary()), 20u);
  EXPECT_EQ(output_list_command(euler_ascii()), "O2,4,1\r");
  EXPECT_EQ(output_list_command(quaternion_binary()), "O2,11\r");
}

TEST(RecordFormat, RejectsWhatItCannotParse) {
  EXPECT_THROW(validate(with_items({2, 3, 1})), pourlab::InputError);
  EXPECT_THROW(validate(with_items({4, 1})), pourlab::InputError);
  EXPECT_THROW(validate(with_items({})), pourlab::InputError);
  RecordFormat b = quaternion_binary();
  b.items = {2, 4};
  EXPECT_THROW(validate(b), pourlab::InputError);
  RecordFormat s = euler_ascii();
  s.stations = "";
  EXPECT_THROW(validate(s), pourlab::InputError);
  s.stations = "9";
  EXPECT_THROW(RecordParser{s}, pourlab::InputError);
}

TEST(RecordParser, ParsesTheExampleWhereNegativesRunIntoThePreviousField) {
  ASSERT_EQ(kExample.size(), 53u);
  const auto records = parse_all(with_items({2, 11, 0}), kExample);
  ASSERT_EQ(records.size(), 1u);
  const Record& r = records[0];
  EXPECT_EQ(r.station, 1);
  EXPECT_EQ(r.status, ' ');
  EXPECT_DOUBLE_EQ(r.position[0], 28.57);
  EXPECT_DOUBLE_EQ(r.position[1], -10.28);
  EXPECT_DOUBLE_EQ(r.position[2], 13.95);
  // -0.9713 ran into " 13.95"; the parser returns the same rotation with w >= 0.
  const Eigen::Quaterniond expected = Eigen::Quaterniond(-0.9713, -0.0093, 0.1473, 0.1855).normalized();
  EXPECT_LT(quaternion_distance(r.attitude(), expected), 1e-12);
  EXPECT_GE(r.quaternion[0], 0.0);
}

TEST(RecordParser, AllNegativeFullWidthFields) {
  const std::string rec = "02*-123.45-999.99-100.00-180.00 -90.00-179.99\r\n";
  ASSERT_EQ(rec.size(), 47u);
  const auto records = parse_all(euler_ascii(), rec);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].station, 2);
  EXPECT_EQ(records[0].status, '*');
  EXPECT_DOUBLE_EQ(records[0].position[1], -999.99);
  EXPECT_TRUE(records[0].has_euler);
  EXPECT_DOUBLE_EQ(records[0].euler_deg[0], -180.0);
  EXPECT_DOUBLE_EQ(records[0].euler_deg[1], -90.0);
  EXPECT_DOUBLE_EQ(records[0].euler_deg[2], -179.99);
}

TEST(RecordParser, InchesAreConvertedToCentimetres) {
  RecordFormat f = euler_ascii();
  f.units = Units::inches;
  const auto records = parse_all(f, "01@  10.00 -20.00   0.50   0.00   0.00   0.00\r\n");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_DOUBLE_EQ(records[0].position[0], 25.4);
  EXPECT_DOUBLE_EQ(records[0].position[1], -50.8);
  EXPECT_DOUBLE_EQ(records[0].position[2], 1.27);
  EXPECT_EQ(records[0].status, '@');
}

TEST(RecordParser, EulerAnglesFollowRzRyRx) {
  const auto records = parse_all(euler_ascii(), "01    0.00   0.00   0.00  90.00   0.00   0.00\r\n");
  ASSERT_EQ(records.size(), 1u);
  // Azimuth 90 deg about z (down): the receiver's x axis points along source +y.
  const Eigen::Vector3d x = records[0].attitude() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.y(), 1.0, 1e-12);
}

TEST(RecordParser, RoundTripsEveryLayout) {
  std::mt19937_64 rng(7);
  RecordFormat inches = euler_ascii();
  inches.units = Units::inches;
  struct Case {
    RecordFormat format;
    double position_tol, q_tol;
  };
  const std::vector<Case> cases = {
      {euler_ascii(), 0.0051, 2e-4},
      {quaternion_ascii(), 0.0051, 2e-4},
      {with_items({2, 11, 0}), 0.0051, 2e-4},
      {with_items({2, 5, 6, 7, 1}), 0.0051, 5e-4},
      {with_items({2, 4, 11, 0, 1}), 0.0051, 2e-4},
      {inches, 0.0051 * 2.54, 2e-4},
      {quaternion_binary(), 166.32 / 32767, 1e-4},
  };
  for (const auto& c : cases) {
    std::string stream;
    std::vector<DevicePose> poses;
    for (int i = 0; i < 200; ++i) {
      poses.push_back(random_pose(rng));
      stream += encode_record(c.format, 1 + i % 2, " @*"[i % 3], poses.back());
    }
    const auto records = parse_all(c.format, stream);
    ASSERT_EQ(records.size(), poses.size()) << output_list_command(c.format);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      expect_matches(records[i], poses[i], c.position_tol, c.q_tol);
      EXPECT_EQ(records[i].station, 1 + static_cast<int>(i % 2));
    }
  }
}

TEST(RecordParser, ByteByByteEqualsAllAtOnce) {
  std::mt19937_64 rng(3);
  for (const RecordFormat& f : {euler_ascii(), quaternion_binary()}) {
    std::string stream = "garbage\x91\x02";
    for (int i = 0; i < 20; ++i) stream += encode_record(f, 1, ' ', random_pose(rng));
    const auto whole = parse_all(f, stream);
    RecordParser p(f);
    std::vector<Record> pieces;
    for (char c : stream) {
      p.push(std::string_view(&c, 1));
      while (auto r = p.next()) pieces.push_back(*r);
    }
    ASSERT_EQ(whole.size(), 20u);
    ASSERT_EQ(pieces.size(), whole.size());
    for (std::size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(pieces[i].position, whole[i].position);
  }
}

TEST(RecordParser, TruncatedRecordDoesNotHideTheNextOne) {
  std::mt19937_64 rng(11);
  for (const RecordFormat& f : {euler_ascii(), quaternion_ascii(), quaternion_binary()}) {
    const DevicePose a = random_pose(rng), b = random_pose(rng);
    const std::string ra = encode_record(f, 1, ' ', a), rb = encode_record(f, 1, ' ', b);
    for (std::size_t cut = 1; cut < ra.size(); ++cut) {
      RecordParser p(f);
      const auto records = parse_all(p, ra.substr(0, cut) + rb);
      ASSERT_EQ(records.size(), 1u) << "cut at " << cut;
      expect_matches(records[0], b, 0.2, 1e-3);
      EXPECT_GE(p.stats().rejected_total() + p.stats().skipped, 1u);
    }
  }
}

TEST(RecordParser, EveryDamagedByteTheFormatCanSeeIsRejected) {
  // Replace each byte by each of a few wrong bytes. Damage that leaves a well-formed,
  // in-range number is invisible to any parser (the protocol has no checksum); an
  // independent oracle (a regular expression per field) says which those are, and every
  // other damage must be rejected.
  const std::string rec = "01 -123.45  -9.99   0.00 -45.50  10.25 179.99\r\n";
  ASSERT_EQ(parse_all(euler_ascii(), rec).size(), 1u);
  const std::regex number(R"(^ *-?[0-9]+\.[0-9]{2}$)");
  const std::string wrong = "x+-. 9\r\n\x80";
  int rejected = 0;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    for (char w : wrong) {
      if (w == rec[i]) continue;
      std::string bad = rec;
      bad[i] = w;
      if (i >= 3 && i < 45) {
        const std::size_t start = 3 + (i - 3) / 7 * 7;
        const std::string field = bad.substr(start, 7);
        const double limit = start < 24 ? 999.99 * 2.54 : start == 31 ? 90.0 : 180.0;
        const bool in_range = std::abs(std::atof(field.c_str())) <= limit;
        if (std::regex_match(field, number) && in_range) continue;
      }
      EXPECT_TRUE(parse_all(euler_ascii(), bad).empty()) << "byte " << i << " -> " << int(w);
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 250);
}

TEST(RecordParser, FieldsMustHaveTheirDecimals) {
  // A quaternion-style number where a position belongs, and a field with no digit.
  EXPECT_TRUE(parse_all(euler_ascii(), "01  1.2345   0.00   0.00   0.00   0.00   0.00\r\n").empty());
  EXPECT_TRUE(parse_all(euler_ascii(), "01     .00   0.00   0.00   0.00   0.00   0.00\r\n").empty());
  EXPECT_TRUE(parse_all(euler_ascii(), "01 --12.00   0.00   0.00   0.00   0.00   0.00\r\n").empty());
  EXPECT_TRUE(parse_all(euler_ascii(), "01  12 .00   0.00   0.00   0.00   0.00   0.00\r\n").empty());
}

TEST(RecordParser, OutOfRangeValuesAreRejected) {
  RecordParser p(euler_ascii());
  EXPECT_TRUE(parse_all(p, "01    0.00   0.00   0.00 180.01   0.00   0.00\r\n").empty());
  EXPECT_TRUE(parse_all(p, "01    0.00   0.00   0.00   0.00  90.50   0.00\r\n").empty());
  EXPECT_TRUE(parse_all(p, "01 9999.99   0.00   0.00   0.00   0.00   0.00\r\n").empty());
  EXPECT_GE(p.stats().rejected[static_cast<int>(Reject::out_of_range)], 3u);
  RecordParser q(quaternion_ascii());
  EXPECT_TRUE(parse_all(q, "01    0.00   0.00   0.00 0.5000 0.5000 0.5000 0.0000\r\n").empty());
  EXPECT_TRUE(parse_all(q, "01    0.00   0.00   0.00 2.0000 0.0000 0.0000 0.0000\r\n").empty());
  EXPECT_GE(q.stats().rejected[static_cast<int>(Reject::bad_quaternion)], 1u);
}

TEST(RecordParser, StationsAndStatusBytes) {
  const std::string base = "0? ";
  const std::string fields = "   1.00   2.00   3.00   0.00   0.00   0.00\r\n";
  for (char s : std::string("0123456789A")) {
    const auto records = parse_all(euler_ascii(), std::string("0") + s + " " + fields);
    EXPECT_EQ(records.size(), (s == '1' || s == '2') ? 1u : 0u) << s;
  }
  for (char st : std::string(" @*X#0")) {
    const auto records = parse_all(euler_ascii(), std::string("01") + st + fields);
    EXPECT_EQ(records.size(), (st == ' ' || st == '@' || st == '*') ? 1u : 0u) << st;
  }
  RecordFormat only2 = euler_ascii();
  only2.stations = "2";
  EXPECT_TRUE(parse_all(only2, "01 " + fields).empty());
}

TEST(RecordParser, ResynchronisesAfterGarbageWithoutLosingValidRecords) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> byte(0, 255), len(0, 60);
  for (const RecordFormat& f : {euler_ascii(), quaternion_ascii(), quaternion_binary()}) {
    std::string stream;
    std::vector<DevicePose> poses;
    for (int i = 0; i < 300; ++i) {
      const int n = len(rng);
      for (int k = 0; k < n; ++k) stream += static_cast<char>(byte(rng));
      poses.push_back(random_pose(rng));
      stream += encode_record(f, 1, ' ', poses.back());
    }
    RecordParser p(f);
    const auto records = parse_all(p, stream);
    ASSERT_EQ(records.size(), poses.size()) << output_list_command(f);
    for (std::size_t i = 0; i < poses.size(); ++i) expect_matches(records[i], poses[i], 0.01, 2e-4);
    EXPECT_EQ(p.stats().bytes, stream.size());
  }
}

TEST(RecordParser, PureGarbageYieldsNothing) {
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string garbage;
  for (int i = 0; i < 200000; ++i) garbage += static_cast<char>(byte(rng));
  for (const RecordFormat& f : {euler_ascii(), quaternion_ascii(), quaternion_binary()})
    EXPECT_TRUE(parse_all(f, garbage).empty());
  // Garbage made of the record's own alphabet is the hard case for a parser that splits
  // on white space; by width it is still rejected.
  std::string alphabet = "0120120 -.9 @*\r\n";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  std::string near;
  for (int i = 0; i < 200000; ++i) near += alphabet[pick(rng)];
  EXPECT_TRUE(parse_all(euler_ascii(), near).empty());
}

TEST(RecordParser, BinaryChecksBit7AndTheMaskBytes) {
  std::mt19937_64 rng(13);
  const DevicePose pose = random_pose(rng);
  const std::string rec = encode_record(quaternion_binary(), 1, ' ', pose);
  ASSERT_EQ(rec.size(), 20u);
  EXPECT_EQ(static_cast<unsigned char>(rec[0]) & 0x80, 0x80);
  for (std::size_t i = 1; i < rec.size(); ++i) EXPECT_EQ(static_cast<unsigned char>(rec[i]) & 0x80, 0) << i;
  ASSERT_EQ(parse_all(quaternion_binary(), rec).size(), 1u);
  // Bit 7 set anywhere else, or a mask bit for a byte that does not exist: rejected.
  for (std::size_t i = 1; i < rec.size(); ++i) {
    std::string bad = rec;
    bad[i] = static_cast<char>(bad[i] | 0x80);
    EXPECT_TRUE(parse_all(quaternion_binary(), bad).empty()) << i;
  }
  std::string bad = rec;
  bad[19] = static_cast<char>(bad[19] | 0x08);
  EXPECT_TRUE(parse_all(quaternion_binary(), bad).empty());
  // A wrong station in the payload.
  std::string station = rec;
  station[1] = '7';
  EXPECT_TRUE(parse_all(quaternion_binary(), station).empty());
  // A quaternion with a damaged component is far from unit length: upright, w = 32767
  // (0x7fff); bit 5 of its high byte (wire byte 11) flipped makes w = 0.75.
  std::string q = encode_record(quaternion_binary(), 1, ' ', DevicePose{});
  ASSERT_EQ(parse_all(quaternion_binary(), q).size(), 1u);
  q[11] = static_cast<char>(q[11] ^ 0x20);
  EXPECT_TRUE(parse_all(quaternion_binary(), q).empty());
}

TEST(RecordParser, ClearForgetsBufferedBytes) {
  RecordParser p(euler_ascii());
  const std::string rec = "01    1.00   2.00   3.00   0.00   0.00   0.00\r\n";
  p.push(rec.substr(0, 20));
  p.clear();
  EXPECT_TRUE(parse_all(p, rec.substr(20)).empty());
  EXPECT_EQ(parse_all(p, rec).size(), 1u);
}
