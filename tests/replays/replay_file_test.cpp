// The replay file: exact round trips, size, and every kind of bad file -- each refused with
// a message naming the file and the line or byte where the trouble is.
#include <gtest/gtest.h>

#include <regex>

#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "core/hash.hpp"
#include "task/replay_file.hpp"

using pourlab::InputError;
using namespace pourlab::task;

namespace {

constexpr const char* kName = "run.replay";

// A session of `n` steps with smooth motion in every column, a gap of lost samples in the
// middle and a message that needs escaping.
Replay sample_replay(long n, bool with_gap = true) {
  Replay r;
  r.header.engine = "0.1.0";
  r.header.task_file = "scripts/tasks/catch.lua";
  r.header.task_hash = 0x0123456789abcdefULL;
  r.header.seed = 18446744073709551615ULL;  // the largest: JSON must keep it exact
  r.header.input = "demo";
  r.header.dt = 1.0 / 120.0;
  r.header.result = {{"score", 87.25}, {"passed", true}, {"state_hash", "00ff00ff00ff00ff"},
                     {"ledger", {{"caught", 101.5}, {"spilled", 3.0}}}};
  for (long i = 0; i < n; ++i) {
    if (with_gap && i == n / 2) {
      for (int k = 0; k < 5; ++k) {
        InputSample lost;
        lost.valid = false;
        lost.message = "tracker lost: \"no data\"\nfor 1 s \xc3\xa9";
        r.samples.push_back(lost);
      }
    }
    const double t = static_cast<double>(i) * r.header.dt;
    InputSample s;
    s.pose.position = {8.0 * std::sin(0.7 * t), 20.0 + 3.0 * std::cos(0.4 * t), -0.5 * t};
    s.pose.orientation = {0.0, 0.3 * std::sin(t), i % 100 == 0 ? -0.0 : 0.0};
    r.samples.push_back(s);
  }
  return r;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void expect_same(const Replay& a, const Replay& b) {
  EXPECT_EQ(a.header.format, b.header.format);
  EXPECT_EQ(a.header.engine, b.header.engine);
  EXPECT_EQ(a.header.task_file, b.header.task_file);
  EXPECT_EQ(a.header.task_hash, b.header.task_hash);
  EXPECT_EQ(a.header.seed, b.header.seed);
  EXPECT_EQ(a.header.input, b.header.input);
  EXPECT_EQ(bits(a.header.dt), bits(b.header.dt));
  EXPECT_EQ(a.header.result, b.header.result);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const auto& s = a.samples[i];
    const auto& t = b.samples[i];
    ASSERT_EQ(s.valid, t.valid) << i;
    if (!s.valid) {
      EXPECT_EQ(s.message, t.message) << i;
      continue;
    }
    for (int k = 0; k < 3; ++k) ASSERT_EQ(bits(s.pose.position[k]), bits(t.pose.position[k])) << i;
    ASSERT_EQ(bits(s.pose.orientation.theta), bits(t.pose.orientation.theta)) << i;
    ASSERT_EQ(bits(s.pose.orientation.phi), bits(t.pose.orientation.phi)) << i;
    ASSERT_EQ(bits(s.pose.orientation.psi), bits(t.pose.orientation.psi)) << i;
  }
}

// The message of the InputError decoding `text` throws (fails the test if none).
std::string error_of(const std::string& text) {
  try {
    decode_replay(text, kName);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted a bad file";
  return "";
}

// Recomputes every check line, as a careful hand edit would, so a test can make a file
// whose checksums are right but whose content is wrong.
std::string reseal(const std::string& text) {
  std::string out;
  std::size_t block = 0, pos = 0;
  long count = 0;
  bool header = true;
  while (pos < text.size()) {
    auto nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size() - 1;
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (line.rfind("check ", 0) == 0) {
      pourlab::Hasher h;
      h.bytes(out.data() + block, out.size() - block);
      out += "check " + std::to_string(count) + " " + hex64(h.value()) + "\n";
      block = out.size();
      header = false;
    } else {
      out += line + "\n";
      if (!header) ++count;
    }
  }
  return out;
}

std::string replace_line(const std::string& text, int number, const std::string& with) {
  std::istringstream in(text);
  std::string line, out;
  for (int n = 1; std::getline(in, line); ++n) out += (n == number ? with : line) + "\n";
  return out;
}

}  // namespace

TEST(ReplayFile, RoundTripsBitForBit) {
  const Replay r = sample_replay(1000);
  const std::string text = encode_replay(r);
  expect_same(r, decode_replay(text, kName));
  // And encoding is a function of the content: same replay, same bytes.
  EXPECT_EQ(encode_replay(decode_replay(text, kName)), text);
}

// A task's controls (docs/replay-format.md, "Controls"): declared in the header, their values
// after the pose on every valid line, in the same exact encoding.
Replay with_controls(long n) {
  Replay r = sample_replay(n);
  r.header.controls = {{"drop", true}, {"valve", false}};
  long i = 0;
  for (auto& s : r.samples) {
    if (!s.valid) continue;
    const double t = static_cast<double>(i++) / 120.0;
    s.controls = {i % 50 < 5 ? 1.0 : 0.0, std::min(1.0, 0.01 * t * t + 1.0 / 3.0)};
  }
  return r;
}

TEST(ReplayFile, ControlsRoundTripBitForBit) {
  const Replay r = with_controls(600);
  const std::string text = encode_replay(r);
  EXPECT_NE(text.find(R"("dt":0.008333333333333333,"controls":[{"name":"drop","kind":"button"},{"name":"valve","kind":"analog"}],"samples")"),
            std::string::npos);
  const Replay back = decode_replay(text, kName);
  expect_same(r, back);
  ASSERT_EQ(back.header.controls, r.header.controls);
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    ASSERT_EQ(back.samples[i].controls.size(), r.samples[i].valid ? 2u : 0u) << i;
    for (std::size_t k = 0; k < back.samples[i].controls.size(); ++k)
      ASSERT_EQ(bits(back.samples[i].controls[k]), bits(r.samples[i].controls[k])) << i;
  }
  EXPECT_EQ(encode_replay(back), text);
}

TEST(ReplayFile, WithoutControlsTheFileIsWhatItWas) {
  // No "controls" in the header and six tokens a line: a recording of a task without
  // controls is byte for byte what an older pourlab wrote (the suite's files read unchanged).
  const std::string text = encode_replay(sample_replay(20, false));
  EXPECT_EQ(text.find("controls"), std::string::npos);
  const Replay back = decode_replay(text, kName);
  EXPECT_TRUE(back.header.controls.empty());
  EXPECT_TRUE(back.samples[3].controls.empty());
}

TEST(ReplayFile, BadControlLinesAndHeadersAreNamed) {
  const std::string text = encode_replay(with_controls(20));
  std::string msg = error_of(reseal(replace_line(text, 6, "1 2 3 4 5 6 0")));
  EXPECT_NE(msg.find("expected 8 values 'x y z theta phi psi drop valve' or '! \"message\"', found 7 tokens"),
            std::string::npos) << msg;
  msg = error_of(reseal(replace_line(text, 6, "1 2 3 4 5 6 0 inf")));
  EXPECT_NE(msg.find("control valve 'inf' is not a finite number"), std::string::npos) << msg;
  std::string head = text.substr(text.find('\n') + 1);
  head = head.substr(0, head.find('\n'));
  const std::string bad = std::regex_replace(head, std::regex(R"("kind":"analog")"), R"("kind":"dial")");
  msg = error_of(reseal(replace_line(text, 2, bad)));
  EXPECT_NE(msg.find("header field 'controls' must be a list of {\"name\": NAME, \"kind\": \"analog\" or \"button\"}"),
            std::string::npos) << msg;
}

TEST(ReplayFile, EmptySessionRoundTrips) {
  Replay r = sample_replay(0, false);
  expect_same(r, decode_replay(encode_replay(r), kName));
}

TEST(ReplayFile, BlocksEndExactlyOnABoundary) {
  for (long n : {kReplayBlock - 1L, static_cast<long>(kReplayBlock), kReplayBlock + 1L, 2L * kReplayBlock}) {
    Replay r = sample_replay(n, false);
    expect_same(r, decode_replay(encode_replay(r), kName));
  }
}

TEST(ReplayFile, IsReadableText) {
  const std::string text = encode_replay(sample_replay(300));
  EXPECT_EQ(text.rfind("pourlab-replay 1\n{\"format\":1,\"engine\":\"0.1.0\",\"task\":{\"file\":"
                       "\"scripts/tasks/catch.lua\",\"hash\":\"0123456789abcdef\"},\"seed\":"
                       "18446744073709551615,\"input\":\"demo\",\"dt\":0.008333333333333333,"
                       "\"samples\":305,\"steps\":300,",
                       0),
            0u)
      << text.substr(0, 300);
  // The first sample: every column starts from +0.0, so zero reads as '='; -0.0 is kept.
  EXPECT_NE(text.find("\ncheck 0 "), std::string::npos);
  EXPECT_NE(text.find("\n= 23 -0 = = -0\n"), std::string::npos) << text.substr(0, 600);
  EXPECT_NE(text.find("\n! \"tracker lost: \\\"no data\\\"\\nfor 1 s \xc3\xa9\"\n"), std::string::npos);
  EXPECT_NE(text.find("\ncheck 256 "), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
}

TEST(ReplayFile, TenMinutesAt120HzIsUnderFiveMegabytes) {
  // Worst realistic case: all six columns move all the time.
  Replay r;
  r.header.engine = "0.1.0";
  r.header.dt = 1.0 / 120.0;
  for (long i = 0; i < 10 * 60 * 120; ++i) {
    const double t = static_cast<double>(i) * r.header.dt;
    InputSample s;
    s.pose.position = {12.0 * std::sin(0.9 * t), 25.0 + 4.0 * std::cos(0.5 * t), 3.0 * std::sin(0.3 * t)};
    s.pose.orientation = {0.2 * std::sin(0.8 * t), 0.9 * std::sin(0.6 * t), 0.1 * std::cos(1.1 * t)};
    r.samples.push_back(s);
  }
  const std::string text = encode_replay(r);
  EXPECT_LT(text.size(), 5u * 1000 * 1000) << text.size();
  expect_same(r, decode_replay(text, kName));
}

TEST(ReplayFile, SavesAndLoads) {
  const auto dir = std::filesystem::temp_directory_path() / "pourlab_replay_file_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.replay").string();
  const Replay r = sample_replay(400);
  save_replay(r, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  expect_same(r, load_replay(path));
  std::filesystem::remove_all(dir);
}

TEST(ReplayFile, MissingFileNamesIt) {
  try {
    load_replay("/nonexistent/dir/x.replay");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.replay: cannot open"), std::string::npos) << e.what();
  }
}

TEST(ReplayFile, UnwritablePathIsAnInputError) {
  EXPECT_THROW(save_replay(sample_replay(3), "/nonexistent/dir/x.replay"), InputError);
}

TEST(ReplayFile, EmptyAndForeignFilesAreNotReplays) {
  EXPECT_EQ(error_of(""), "run.replay: byte 0: the file is empty: not a pourlab replay");
  EXPECT_NE(error_of("hello\nworld\n").find("run.replay: line 1 (byte 0): not a pourlab replay"), std::string::npos);
  EXPECT_NE(error_of("PK\x03\x04 binary").find("not a pourlab replay"), std::string::npos);
}

TEST(ReplayFile, FutureVersionSaysSo) {
  const std::string text = reseal(replace_line(encode_replay(sample_replay(10)), 1, "pourlab-replay 2"));
  EXPECT_EQ(error_of(text), "run.replay: line 1 (byte 15): format version 2 is newer than this pourlab "
                            "reads (1): replay it with a newer pourlab");
  // Even when the rest of a future file is something we cannot check.
  EXPECT_NE(error_of("pourlab-replay 7\nwhatever\n").find("format version 7 is newer"), std::string::npos);
}

TEST(ReplayFile, BadVersionIsNamed) {
  for (const char* v : {"pourlab-replay 0", "pourlab-replay x", "pourlab-replay 1.0", "pourlab-replay "}) {
    const std::string text = reseal(replace_line(encode_replay(sample_replay(3)), 1, v));
    EXPECT_NE(error_of(text).find("run.replay: line 1 (byte 15): bad format version"), std::string::npos) << v;
  }
}

TEST(ReplayFile, EveryTruncationIsCaught) {
  const std::string text = encode_replay(sample_replay(600));
  // Every proper prefix past the magic word; the interesting ones (line and block ends)
  // densely, the rest sparsely to keep the test quick.
  for (std::size_t n = 15; n < text.size(); n += (text[n - 1] == '\n' || n % 97 == 0) ? 1 : 13) {
    const std::string msg = error_of(text.substr(0, n));
    EXPECT_EQ(msg.rfind("run.replay: ", 0), 0u) << n << ": " << msg;
    EXPECT_NE(msg.find("truncated"), std::string::npos) << n << ": " << msg;
  }
}

TEST(ReplayFile, TruncationAtABlockBoundaryCountsSamples) {
  const std::string text = encode_replay(sample_replay(600, false));
  const auto cut = text.find("\ncheck 256 ");
  const std::string prefix = text.substr(0, text.find('\n', cut + 1) + 1);
  EXPECT_NE(error_of(prefix).find("the file ends after 256 of the header's 600 samples: truncated"), std::string::npos)
      << error_of(prefix);
}

TEST(ReplayFile, AMidLineCutNamesLineAndByte) {
  const std::string text = encode_replay(sample_replay(10, false));
  const std::string prefix = text.substr(0, text.size() - 3);
  const std::string msg = error_of(prefix);
  EXPECT_NE(msg.find("the file ends in the middle of a line: truncated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("run.replay: line 14 (byte "), std::string::npos) << msg;
}

TEST(ReplayFile, EverySingleByteCorruptionIsCaught) {
  const std::string text = encode_replay(sample_replay(300));
  for (std::size_t i = 0; i < text.size(); ++i) {
    for (const int flip : {0x01, 0x20}) {
      std::string bad = text;
      bad[i] = static_cast<char>(static_cast<unsigned char>(bad[i]) ^ flip);
      try {
        decode_replay(bad, kName);
        ADD_FAILURE() << "a corrupt byte " << i << " was accepted";
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("run.replay: ", 0), 0u) << e.what();
      }
    }
  }
}

TEST(ReplayFile, CorruptSampleIsLocatedToItsBlock) {
  const std::string text = encode_replay(sample_replay(600, false));
  // A digit in the 300th sample (line 303, in the second block: lines 261-516, after the
  // magic, header and check lines and the first block of 256 with its check line).
  std::size_t pos = 0;
  for (int n = 1; n < 303; ++n) pos = text.find('\n', pos) + 1;
  const std::size_t digit = text.find_first_of("123456789", pos);
  std::string bad = text;
  bad[digit] = bad[digit] == '9' ? '8' : static_cast<char>(bad[digit] + 1);
  const std::string msg = error_of(bad);
  EXPECT_NE(msg.find("run.replay: lines 261-516 (bytes "), std::string::npos) << msg;
  EXPECT_NE(msg.find("checksum mismatch"), std::string::npos) << msg;
  EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
}

TEST(ReplayFile, CorruptHeaderIsCaughtByItsChecksum) {
  const std::string text = encode_replay(sample_replay(10));
  std::string bad = text;
  bad[bad.find("\"seed\":") + 8] ^= 0x01;  // a changed seed is still valid JSON
  EXPECT_NE(error_of(bad).find("run.replay: lines 1-2 (bytes 0-"), std::string::npos) << error_of(bad);
}

TEST(ReplayFile, BadSampleLinesAreNamed) {
  const std::string text = encode_replay(sample_replay(20, false));
  struct Case {
    const char* line;
    const char* expect;
  } cases[] = {
      {"1 2 3 4 5", "run.replay: line 6 (byte "},
      {"1 2 3 4 5", "expected 6 values 'x y z theta phi psi' or '! \"message\"', found 5 tokens"},
      {"1 2 3 4 5 6 7", "found 7 tokens"},
      {"", "found 0 tokens"},
      {"1 2 abc 4 5 6", "z 'abc' is not a finite number, '=', '~D' or '^D' (D base 36)"},
      {"1 2 3 4 5 nan", "psi 'nan' is not a finite number"},
      {"1  2 3 4 5 6", "y '' is not a finite number"},
      {"1 2 3 4 5 6\r", "psi '6\r' is not a finite number"},
      {"! tracker lost", "an invalid sample's message must be one JSON string"},
      {"! 42", "an invalid sample's message must be one JSON string"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(reseal(replace_line(text, 6, c.line)));
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.line << " -> " << msg;
  }
  // The byte offset points at the bad value: line 6 starts after 5 lines.
  std::size_t start = 0;
  for (int n = 1; n < 6; ++n) start = text.find('\n', start) + 1;
  const std::string msg = error_of(reseal(replace_line(text, 6, "1 2 abc 4 5 6")));
  EXPECT_NE(msg.find("line 6 (byte " + std::to_string(start + 4) + "): z 'abc'"), std::string::npos) << msg;
}

TEST(ReplayFile, BadHeadersAreNamed) {
  const std::string text = encode_replay(sample_replay(4, false));
  std::istringstream in(text);
  std::string magic, header;
  std::getline(in, magic);
  std::getline(in, header);
  auto with = [&](const std::string& key, const std::string& json_value) {
    auto j = nlohmann::ordered_json::parse(header);
    if (json_value.empty()) {
      j.erase(key);
    } else {
      j[key] = nlohmann::ordered_json::parse(json_value);
    }
    if (key == "samples" && j["steps"].get<long>() > j["samples"].get<long>()) j["steps"] = j["samples"];
    return error_of(reseal(replace_line(text, 2, j.dump())));
  };
  EXPECT_NE(with("seed", "").find("run.replay: line 2 (byte 17): the header lacks 'seed'"), std::string::npos);
  EXPECT_NE(with("seed", "-1").find("header field 'seed' must be a non-negative integer"), std::string::npos);
  EXPECT_NE(with("dt", "0").find("header field 'dt' must be a positive number"), std::string::npos);
  EXPECT_NE(with("dt", "\"fast\"").find("'dt' must be a positive number"), std::string::npos);
  EXPECT_NE(with("task", "\"catch\"").find("'task' must be an object"), std::string::npos);
  EXPECT_NE(with("task", "{\"file\":\"a.lua\",\"hash\":\"xyz\"}").find("'task.hash' must be 16 lowercase hex digits"),
            std::string::npos);
  EXPECT_NE(with("task", "{\"hash\":\"0123456789abcdef\"}").find("lacks 'task.file'"), std::string::npos);
  EXPECT_NE(with("result", "[1]").find("'result' must be an object"), std::string::npos);
  EXPECT_NE(with("format", "2").find("'format' must be the version of line 1 (1)"), std::string::npos);
  EXPECT_NE(with("samples", "5").find("the file ends after 4 of the header's 5 samples: truncated"), std::string::npos);
  EXPECT_NE(with("samples", "3").find("line 7 (byte "), std::string::npos);
  EXPECT_NE(with("samples", "3").find("more samples than the header's 3"), std::string::npos);
  EXPECT_NE(with("steps", "3").find("the header says 3 steps, the file has 4"), std::string::npos);
  const std::string not_json = error_of(reseal(replace_line(text, 2, "{\"format\":1,")));
  EXPECT_NE(not_json.find("run.replay: line 2 (byte "), std::string::npos) << not_json;
  EXPECT_NE(not_json.find("the header is not valid JSON"), std::string::npos) << not_json;
  EXPECT_NE(error_of(reseal(replace_line(text, 2, "[1,2]"))).find("the header is not a JSON object"), std::string::npos);
}

// A hand-made header: "touch" in the result is printed and echoed by `pourlab replay`, and a
// number past a double's is valid JSON that nlohmann refuses with out_of_range, not parse_error.
// Each was an "internal error" (exit 1), or printed -9223372036854775808 pulses.
TEST(ReplayFile, HostileTouchAndHugeNumbersInTheHeaderAreNamed) {
  const std::string text = encode_replay(sample_replay(4, false));
  std::istringstream in(text);
  std::string magic, header;
  std::getline(in, magic);
  std::getline(in, header);
  auto header_with_touch = [&](const std::string& touch) {
    auto j = nlohmann::ordered_json::parse(header);
    j["result"]["touch"] = nlohmann::ordered_json::parse(touch);
    return j.dump();
  };
  auto with_touch = [&](const std::string& touch) {
    return error_of(reseal(replace_line(text, 2, header_with_touch(touch))));
  };
  const std::string want = "header field 'result.touch' must be {\"pulses\": N";
  for (const char* bad : {"[1,2]", "{\"pulses\":\"x\"}", "{\"pulses\":null}", "{\"pulses\":-3}", "{\"pulses\":1e300}",
                          "{\"pulses\":18446744073709551615}", "{\"pulses\":1.5}", "{\"on_s\":\"2\"}", "{\"on_s\":-1}",
                          "{\"peak\":5}", "{\"x\\n\":1}"}) {
    const std::string msg = with_touch(bad);
    EXPECT_NE(msg.find("run.replay: line 2 (byte 17): " + want), std::string::npos) << bad << " -> " << msg;
  }
  EXPECT_NO_THROW(decode_replay(
      reseal(replace_line(text, 2, header_with_touch("{\"pulses\":14,\"commands\":20,\"on_s\":2.345,\"peak\":0.613}"))),
      kName));
  // Spliced as text, so 1e999 reaches the reader as written.
  std::string huge = header_with_touch("{\"pulses\":1}");
  huge.replace(huge.find("\"pulses\":1}"), 11, "\"pulses\":1e999}");
  EXPECT_NE(error_of(reseal(replace_line(text, 2, huge))).find("line 2 (byte 17): the header holds a number too large for a double"),
            std::string::npos);
  const std::string msg = error_of(reseal(replace_line(text, 6, "! 1e999")));
  EXPECT_NE(msg.find("an invalid sample's message must be one JSON string"), std::string::npos) << msg;
}

TEST(ReplayFile, BadCheckLinesAreNamed) {
  const std::string text = encode_replay(sample_replay(4, false));
  EXPECT_NE(error_of(replace_line(text, 3, "check 0 123")).find("run.replay: line 3 (byte "), std::string::npos);
  EXPECT_NE(error_of(replace_line(text, 3, "check 0 123")).find("bad check line 'check 0 123'"), std::string::npos);
  EXPECT_NE(error_of(replace_line(text, 3, "check x 0123456789abcdef")).find("bad check line"), std::string::npos);
  // A check line that miscounts (its own bytes are outside the checksum).
  std::string miscount = text;
  miscount.replace(miscount.rfind("check 4 "), 8, "check 5 ");
  EXPECT_NE(error_of(miscount).find("the check line counts 5 samples so far, the file has 4: corrupt"), std::string::npos)
      << error_of(miscount);
}

TEST(ReplayFile, AMissingCheckLineIsCaught) {
  // Two blocks with the check line between them removed: 257+ lines without a check.
  const std::string text = encode_replay(sample_replay(600, false));
  const auto at = text.find("\ncheck 256 ") + 1;
  std::string bad = text;
  bad.erase(at, text.find('\n', at) + 1 - at);
  const std::string msg = error_of(bad);
  EXPECT_NE(msg.find("256 lines since line 4 without a check line"), std::string::npos) << msg;
}

TEST(ReplayFile, EncodingRefusesWhatNoSessionMakes) {
  Replay r = sample_replay(3, false);
  r.samples[1].pose.position.x() = std::nan("");
  EXPECT_THROW(encode_replay(r), std::invalid_argument);
  r = sample_replay(3, false);
  r.header.dt = 0;
  EXPECT_THROW(encode_replay(r), std::invalid_argument);
  r = sample_replay(3, false);
  r.header.result = 5;
  EXPECT_THROW(encode_replay(r), std::invalid_argument);
}

TEST(ReplayFile, ContentHashIsFnv1a64) {
  EXPECT_EQ(content_hash(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(content_hash("a"), 0xaf63dc4c8601ec8cULL);  // the published FNV-1a 64 test vector
  EXPECT_EQ(hex64(0xabcULL), "0000000000000abc");
}
