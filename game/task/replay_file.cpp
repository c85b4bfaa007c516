// The replay file's layout: magic line, JSON header, sample lines, checksummed blocks
// (docs/replay-format.md is the reference; replay_values.hpp the value tokens).
#include "task/replay_file.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <sys/stat.h>

#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/hash.hpp"
#include "core/text_quote.hpp"
#include "task/replay_values.hpp"

namespace pourlab::task {
namespace {

constexpr std::string_view kMagic = "pourlab-replay ";
constexpr std::string_view kSignature = "signature ";
constexpr std::string_view kPause = "pause ";
constexpr std::string_view kPoseAge = "age ";
constexpr int kColumns = 6;  // the pose's; the declared controls' columns follow
constexpr std::array<const char*, kColumns> kColumnNames{"x", "y", "z", "theta", "phi", "psi"};

std::vector<double> columns_of(const InputSample& s, std::size_t controls) {
  const auto& p = s.pose;
  std::vector<double> v{p.position.x(), p.position.y(), p.position.z(),
                        p.orientation.theta, p.orientation.phi, p.orientation.psi};
  for (std::size_t i = 0; i < controls; ++i) v.push_back(i < s.controls.size() ? s.controls[i] : 0.0);
  return v;
}

geometry::Pose pose_of(const std::vector<double>& v) {
  geometry::Pose p;
  p.position = geometry::Vec3(v[0], v[1], v[2]);
  p.orientation = {v[3], v[4], v[5]};
  return p;
}

std::string check_line(long count, std::string_view block) {
  Hasher h;
  h.bytes(block.data(), block.size());
  return "check " + std::to_string(count) + " " + hex64(h.value()) + "\n";
}

// ---- reading ---------------------------------------------------------------------------

struct Line {
  std::string_view text;  // without the newline
  long number = 0;        // 1-based
  std::size_t offset = 0; // byte offset of its first character
};

// Hands out the file's lines one by one, refusing a last line without its newline (a
// writer always ends the file with one, so a missing one means the file was cut short).
class Lines {
 public:
  Lines(std::string_view text, const std::string& name) : text_(text), name_(name) {}
  bool at_end() const { return pos_ >= text_.size(); }
  std::size_t offset() const { return pos_; }
  long number() const { return number_; }
  Line next() {
    const auto nl = text_.find('\n', pos_);
    Line line{{}, number_ + 1, pos_};
    if (nl == std::string_view::npos) {
      throw InputError(at(name_, "line " + std::to_string(line.number) + " (byte " +
                                     std::to_string(pos_) +
                                     "): the file ends in the middle of a line: truncated"));
    }
    line.text = text_.substr(pos_, nl - pos_);
    pos_ = nl + 1;
    ++number_;
    return line;
  }

 private:
  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  long number_ = 0;
};

std::string where(const Line& l, std::size_t column = 0) {
  return "line " + std::to_string(l.number) + " (byte " + std::to_string(l.offset + column) + ")";
}

struct Block {
  std::vector<Line> lines;
  long count = 0;  // what its check line says: samples so far
};

// Reads lines up to and including the next check line and verifies the checksum before
// anything in the block is interpreted, so a corrupt byte is reported as corruption (with
// the lines it lies in) rather than as whatever nonsense it happens to make of a line.
class BlockReader {
 public:
  BlockReader(std::string_view text, const std::string& name) : text_(text), name_(name), lines_(text, name) {}
  bool at_end() const { return lines_.at_end(); }
  std::size_t offset() const { return lines_.offset(); }
  long line_number() const { return lines_.number(); }

  Block next(std::size_t max_lines, const char* what) {
    Block block;
    const std::size_t start = lines_.offset();
    const long first_line = lines_.number() + 1;
    for (;;) {
      if (lines_.at_end()) {
        throw InputError(at(name_, "byte " + std::to_string(lines_.offset()) + " (after line " +
                                       std::to_string(lines_.number()) + "): the file ends inside " +
                                       what + " that began on line " + std::to_string(first_line) +
                                       ", before its check line: truncated"));
      }
      const Line line = lines_.next();
      if (line.text.starts_with("check ")) {
        verify(block, line, start, first_line);
        return block;
      }
      if (block.lines.size() == max_lines) {
        throw InputError(at(name_, where(line) + ": " + std::to_string(max_lines) +
                                       " lines since line " + std::to_string(first_line) +
                                       " without a check line: corrupt (a check line is damaged) "
                                       "or not a pourlab replay"));
      }
      block.lines.push_back(line);
    }
  }

 private:
  void verify(Block& block, const Line& check, std::size_t start, long first_line) {
    // "check COUNT HASH": COUNT decimal, HASH 16 lowercase hex digits.
    const std::string_view rest = check.text.substr(6);
    const auto space = rest.find(' ');
    bool ok = space != std::string_view::npos && rest.size() - space - 1 == 16;
    long count = 0;
    std::uint64_t hash = 0;
    if (ok) {
      const auto rc = std::from_chars(rest.data(), rest.data() + space, count);
      ok = rc.ec == std::errc{} && rc.ptr == rest.data() + space && count >= 0;
      const auto hex = rest.substr(space + 1);
      const auto rh = std::from_chars(hex.data(), hex.data() + hex.size(), hash, 16);
      ok = ok && rh.ec == std::errc{} && rh.ptr == hex.data() + hex.size() &&
           hex.find_first_of("ABCDEF+-") == std::string_view::npos;
    }
    if (!ok) {
      throw InputError(at(name_, where(check) + ": bad check line " + quote(check.text) +
                                     " (expected 'check COUNT HASH', HASH 16 hex digits): corrupt"));
    }
    Hasher h;
    h.bytes(text_.data() + start, check.offset - start);
    if (h.value() != hash) {
      throw InputError(at(name_, "lines " + std::to_string(first_line) + "-" +
                                     std::to_string(check.number - 1) + " (bytes " +
                                     std::to_string(start) + "-" + std::to_string(check.offset) +
                                     "): checksum mismatch (line " + std::to_string(check.number) +
                                     " says " + hex64(hash) + ", the bytes hash to " +
                                     hex64(h.value()) + "): the file is corrupt in these lines"));
    }
    block.count = count;
  }

  std::string_view text_;
  const std::string& name_;
  Lines lines_;
};

int parse_magic(const Line& line, const std::string& name) {
  const std::string expected = std::string(kMagic) + std::to_string(kReplayFormat);
  if (!line.text.starts_with(kMagic)) {
    throw InputError(at(name, where(line) + ": not a pourlab replay (the first line should be '" +
                                  expected + "')"));
  }
  const auto v = line.text.substr(kMagic.size());
  int version = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), version);
  if (r.ec != std::errc{} || r.ptr != v.data() + v.size() || version < 1) {
    throw InputError(at(name, where(line, kMagic.size()) + ": bad format version " +
                                  quote(v) + " (expected '" + expected + "'" +
                                  (v.ends_with('\r') ? "; the file has Windows line ends (CRLF)" : "") + ")"));
  }
  if (version > kReplayFormat) {
    throw InputError(at(name, where(line, kMagic.size()) + ": format version " +
                                  std::to_string(version) + " is newer than this pourlab reads (" +
                                  std::to_string(kReplayFormat) +
                                  "): replay it with a newer pourlab"));
  }
  return version;
}

struct HeaderCounts {
  long samples = 0;
  long steps = 0;
};

ReplayHeader parse_header(const Line& line, int version, const std::string& name, HeaderCounts& counts) {
  const std::string loc = where(line);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line.text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based within the line.
    const std::size_t col = e.byte > 0 ? e.byte - 1 : 0;
    throw InputError(at(name, where(line, col) + ": the header is not valid JSON"));
  } catch (const nlohmann::json::out_of_range&) {
    // 1e999 is valid JSON but no double: the parser throws out_of_range, not parse_error.
    throw InputError(at(name, loc + ": the header holds a number too large for a double (over 1.8e308)"));
  }
  if (!j.is_object()) throw InputError(at(name, loc + ": the header is not a JSON object"));
  auto field = [&](const char* key) -> const nlohmann::json& {
    const auto it = j.find(key);
    if (it == j.end()) throw InputError(at(name, loc + ": the header lacks '" + std::string(key) + "'"));
    return *it;
  };
  auto bad = [&](const std::string& key, const char* want) {
    return InputError(at(name, loc + ": header field '" + key + "' must be " + want));
  };
  auto string_field = [&](const nlohmann::json& parent, const char* key, const std::string& path) {
    const auto it = parent.find(key);
    if (it == parent.end()) throw InputError(at(name, loc + ": the header lacks '" + path + "'"));
    if (!it->is_string()) throw bad(path, "a string");
    return it->get<std::string>();
  };
  auto count_field = [&](const char* key) {
    const auto& f = field(key);
    if (!f.is_number_integer() || f.get<long long>() < 0) throw bad(key, "a non-negative integer");
    return static_cast<long>(f.get<long long>());
  };

  ReplayHeader h;
  const auto& fmt = field("format");
  if (!fmt.is_number_integer() || fmt.get<long long>() != version) {
    throw bad("format", ("the version of line 1 (" + std::to_string(version) + ")").c_str());
  }
  h.format = version;
  h.engine = string_field(j, "engine", "engine");
  const auto& task = field("task");
  if (!task.is_object()) throw bad("task", "an object {\"file\": ..., \"hash\": ...}");
  h.task_file = string_field(task, "file", "task.file");
  const std::string hash = string_field(task, "hash", "task.hash");
  {
    const auto r = std::from_chars(hash.data(), hash.data() + hash.size(), h.task_hash, 16);
    if (hash.size() != 16 || r.ec != std::errc{} || r.ptr != hash.data() + hash.size() ||
        hash.find_first_of("ABCDEF+-") != std::string::npos) {
      throw bad("task.hash", "16 lowercase hex digits");
    }
  }
  const auto& seed = field("seed");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<long long>() >= 0)) {
    throw bad("seed", "a non-negative integer");
  }
  h.seed = seed.get<std::uint64_t>();
  h.input = string_field(j, "input", "input");
  const auto& dt = field("dt");
  if (!dt.is_number() || !(dt.get<double>() > 0) || !std::isfinite(dt.get<double>())) {
    throw bad("dt", "a positive number (seconds)");
  }
  h.dt = dt.get<double>();
  if (const auto it = j.find("controls"); it != j.end()) {
    const auto want = "a list of {\"name\": NAME, \"kind\": \"analog\" or \"button\"}";
    if (!it->is_array() || it->size() > 64) throw bad("controls", want);
    for (const auto& c : *it) {
      if (!c.is_object() || !c.contains("name") || !c["name"].is_string() || c["name"].get<std::string>().empty() ||
          !c.contains("kind") || !c["kind"].is_string())
        throw bad("controls", want);
      const std::string kind = c["kind"].get<std::string>();
      if (kind != "analog" && kind != "button") throw bad("controls", want);
      h.controls.push_back({c["name"].get<std::string>(), kind == "button"});
    }
  }
  counts.samples = count_field("samples");
  counts.steps = count_field("steps");
  if (counts.steps > counts.samples) throw bad("steps", "at most 'samples'");
  const auto& result = field("result");
  if (!result.is_object()) throw bad("result", "an object");
  // The result's "touch" (docs/replay-format.md, "Touch"): `pourlab replay` prints and echoes
  // it, so a hand-made one must be what a recording writes, never a string or 1e300 pulses.
  if (const auto t = result.find("touch"); t != result.end()) {
    const auto want = "{\"pulses\": N, \"commands\": N, \"on_s\": S, \"peak\": 0..1} (whole N >= 0, S >= 0)";
    if (!t->is_object()) throw bad("result.touch", want);
    for (const auto& [key, v] : t->items()) {
      const bool count = key == "pulses" || key == "commands";
      const bool ok = count ? v.is_number_unsigned() && v.get<std::uint64_t>() <= (1ULL << 53)
                      : key == "on_s" ? v.is_number() && v.get<double>() >= 0 && v.get<double>() <= 1e9
                      : key == "peak" ? v.is_number() && v.get<double>() >= 0 && v.get<double>() <= 1
                                      : false;
      if (!ok) throw bad("result.touch", want);
    }
  }
  h.result = result;
  return h;
}

InputSample parse_sample(const Line& line, std::vector<replay_values::Column>& cols,
                         const std::vector<ControlDecl>& controls, const std::string& name) {
  InputSample s;
  if (line.text.starts_with("! ")) {
    nlohmann::json msg;
    try {
      msg = nlohmann::json::parse(line.text.substr(2));
    } catch (const nlohmann::json::exception&) {  // not JSON, or a number past a double's (1e999)
    }
    if (!msg.is_string()) {
      throw InputError(at(name, where(line, 2) + ": an invalid sample's message must be one JSON "
                                                 "string, as in: ! \"tracker lost\""));
    }
    s.valid = false;
    s.message = msg.get<std::string>();
    return s;
  }
  const int columns = static_cast<int>(cols.size());
  std::vector<double> v(cols.size());
  std::size_t pos = 0;
  for (int c = 0; c < columns; ++c) {
    const auto space = line.text.find(' ', pos);
    const bool last = c == columns - 1;
    if ((space == std::string_view::npos) != last) {
      // Count the tokens for the message.
      int n = 1;
      for (char ch : line.text) n += ch == ' ';
      std::string names = "x y z theta phi psi";
      for (const auto& k : controls) names += " " + k.name;
      throw InputError(at(name, where(line) + ": expected " + std::to_string(columns) + " values '" + names +
                                    "' or '! \"message\"', found " +
                                    std::to_string(line.text.empty() ? 0 : n) + " tokens"));
    }
    const auto token = line.text.substr(pos, last ? std::string_view::npos : space - pos);
    const auto value = replay_values::decode(token, cols[c]);
    if (!value) {
      const std::string column = c < kColumns ? kColumnNames[static_cast<std::size_t>(c)]
                                              : "control " + controls[static_cast<std::size_t>(c - kColumns)].name;
      throw InputError(at(name, where(line, pos) + ": " + column + " '" + std::string(token) +
                                    "' is not a finite number, '=', '~D' or '^D' (D base 36)"));
    }
    v[static_cast<std::size_t>(c)] = *value;
    pos = space + 1;
  }
  s.pose = pose_of(v);
  s.controls.assign(v.begin() + kColumns, v.end());
  return s;
}

// "pause SECONDS" (docs/replay-format.md, "Pauses"): a positive, finite number of seconds.
ReplayPause parse_pause(const Line& line, long at_sample, const std::string& name) {
  const std::string_view token = line.text.substr(kPause.size());
  double seconds = 0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), seconds);
  if (token.empty() || r.ec != std::errc{} || r.ptr != token.data() + token.size() || !(seconds > 0) ||
      !std::isfinite(seconds)) {
    throw InputError(at(name, where(line, kPause.size()) + ": a pause must last a positive number of seconds, as in: pause 2.5"));
  }
  return {at_sample, seconds};
}

// "age MS" (docs/replay-format.md, "Pose ages"): a finite number of milliseconds, >= 0.
ReplayPoseAge parse_pose_age(const Line& line, long at_sample, const std::string& name) {
  const std::string_view token = line.text.substr(kPoseAge.size());
  double ms = -1;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), ms);
  if (token.empty() || r.ec != std::errc{} || r.ptr != token.data() + token.size() || !(ms >= 0) || !std::isfinite(ms)) {
    throw InputError(at(name, where(line, kPoseAge.size()) +
                                  ": a pose age must be a number of milliseconds, 0 or more, as in: age 12.5"));
  }
  return {at_sample, ms};
}

// The lines between samples that are no samples (pauses, pose ages), each with the sample
// lines before it, in the order they are written: by place, a frame's age before a pause
// that starts after it. Throws std::invalid_argument for a value no session records.
struct ExtraLine {
  long at_sample;
  std::string text;
};
std::vector<ExtraLine> extra_lines(const Replay& r) {
  std::vector<ExtraLine> out;
  out.reserve(r.pauses.size() + r.pose_ages.size());
  for (const auto& a : r.pose_ages) {
    if (!(a.ms >= 0) || !std::isfinite(a.ms)) throw std::invalid_argument("replay: a pose age must be finite and >= 0");
    out.push_back({a.at_sample, std::string(kPoseAge) + nlohmann::json(a.ms).dump()});
  }
  for (const auto& p : r.pauses) {
    if (!(p.seconds > 0) || !std::isfinite(p.seconds)) throw std::invalid_argument("replay: a pause must last a positive time");
    out.push_back({p.at_sample, std::string(kPause) + nlohmann::json(p.seconds).dump()});
  }
  std::stable_sort(out.begin(), out.end(), [](const ExtraLine& a, const ExtraLine& b) { return a.at_sample < b.at_sample; });
  return out;
}

}  // namespace

long Replay::steps() const {
  long n = 0;
  for (const auto& s : samples) n += s.valid ? 1 : 0;
  return n;
}

PoseAgeSummary summarize_pose_ages(const std::vector<ReplayPoseAge>& ages) {
  PoseAgeSummary out;
  out.frames = ages.size();
  if (ages.empty()) return out;
  std::vector<double> ms;
  ms.reserve(ages.size());
  for (const auto& a : ages) ms.push_back(a.ms);
  std::sort(ms.begin(), ms.end());
  // Nearest rank: the smallest value with at least p of the values at or below it.
  const auto rank = [&](double p) { return ms[static_cast<std::size_t>(std::ceil(p * static_cast<double>(ms.size()))) - 1]; };
  out.median = rank(0.5);
  out.p95 = rank(0.95);
  out.max = ms.back();
  return out;
}

std::uint64_t content_hash(std::string_view bytes) { return hash_bytes(bytes); }

std::string hex64(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

std::string encode_replay(const Replay& r) {
  const auto& h = r.header;
  if (!(h.dt > 0) || !std::isfinite(h.dt)) throw std::invalid_argument("replay: dt must be positive");
  if (!h.result.is_object()) throw std::invalid_argument("replay: result must be a JSON object");
  // ordered_json keeps the fields in the order a person reads them.
  nlohmann::ordered_json j;
  j["format"] = kReplayFormat;
  j["engine"] = h.engine;
  j["task"] = {{"file", h.task_file}, {"hash", hex64(h.task_hash)}};
  j["seed"] = h.seed;
  j["input"] = h.input;
  j["dt"] = h.dt;
  // Only when there are controls: a recording without them is byte for byte what it was.
  if (!h.controls.empty()) {
    j["controls"] = nlohmann::ordered_json::array();
    for (const auto& c : h.controls)
      j["controls"].push_back({{"name", c.name}, {"kind", c.button ? "button" : "analog"}});
  }
  j["samples"] = r.samples.size();
  j["steps"] = r.steps();
  j["result"] = nlohmann::ordered_json::parse(h.result.dump());

  std::string out;
  out.reserve(64 + r.samples.size() * 48);
  std::size_t block_start = 0;
  out += kMagic;
  out += std::to_string(kReplayFormat) + "\n";
  out += j.dump() + "\n";
  out += check_line(0, out);

  std::vector<replay_values::Column> cols(kColumns + h.controls.size());
  long count = 0;
  // Blocks are counted in lines (samples, pause and age lines); without those that is
  // samples, so a file without them is byte for byte what it was before they existed.
  long in_block = 0;
  const std::vector<ExtraLine> extras = extra_lines(r);
  std::size_t extra = 0;
  const auto end_line = [&](bool last) {
    out += '\n';
    if (++in_block == kReplayBlock || last) {
      out += check_line(count, std::string_view(out).substr(block_start));
      block_start = out.size();
      in_block = 0;
    }
  };
  const auto extras_before = [&](long sample, bool nothing_after) {
    for (; extra < extras.size() && extras[extra].at_sample <= sample; ++extra) {
      out += extras[extra].text;
      end_line(nothing_after && extra + 1 == extras.size());
    }
  };
  block_start = out.size();
  for (const auto& s : r.samples) {
    extras_before(count, false);
    if (s.valid) {
      const auto v = columns_of(s, h.controls.size());
      for (std::size_t c = 0; c < v.size(); ++c) {
        if (!std::isfinite(v[c])) throw std::invalid_argument("replay: non-finite value in sample " + std::to_string(count));
        if (c > 0) out += ' ';
        replay_values::encode(v[c], cols[c], out);
      }
    } else {
      out += "! " + nlohmann::json(s.message).dump();
    }
    ++count;
    end_line(count == static_cast<long>(r.samples.size()) && extra == extras.size());  // extra lines left come after it
  }
  extras_before(count, true);
  if (extra != extras.size()) throw std::invalid_argument("replay: a pause or pose age after the last sample or out of order");
  return out;
}

SignedText split_signature(std::string_view text) {
  // The trailer is the last line; what comes before it is read as any replay is.
  if (text.size() < 2 || text.back() != '\n') return {text, {}};
  const auto start = text.rfind('\n', text.size() - 2);
  if (start == std::string_view::npos) return {text, {}};
  const std::string_view last = text.substr(start + 1, text.size() - start - 2);
  if (!last.starts_with(kSignature)) return {text, {}};
  return {text.substr(0, start + 1), last.substr(kSignature.size())};
}

std::string signature_line(std::string_view signature) {
  return std::string(kSignature) + std::string(signature) + "\n";
}

Replay decode_replay(std::string_view whole, const std::string& name) {
  const SignedText signed_text = split_signature(whole);
  const std::string_view text = signed_text.content;
  if (text.empty()) throw InputError(at(name, "byte 0: the file is empty: not a pourlab replay"));
  // The magic line is looked at before its block's checksum, so that a file of some other
  // kind is called that, not "corrupt".
  {
    Lines probe(text, name);
    const auto nl = text.find('\n');
    if (nl == std::string_view::npos && !text.starts_with(kMagic)) {
      throw InputError(at(name, "line 1 (byte 0): not a pourlab replay (the first line should be 'pourlab-replay " +
                                    std::to_string(kReplayFormat) + "')"));
    }
    parse_magic(probe.next(), name);
  }
  BlockReader blocks(text, name);
  const Block head = blocks.next(2, "the header");
  if (head.lines.size() != 2 || head.count != 0) {
    throw InputError(at(name, "line " + std::to_string(head.lines.size() + 1) +
                                  ": expected the magic line, one header line, then 'check 0 HASH'"));
  }
  const int version = parse_magic(head.lines[0], name);
  HeaderCounts counts;
  Replay r;
  r.header = parse_header(head.lines[1], version, name, counts);
  // The header's count is checked before it sizes anything: "samples": 10^18 reached
  // vector::reserve. Past the cap it is refused; within it, no more is reserved than the
  // file has lines (a sample takes one), and a count the file falls short of is then
  // reported as truncation, where the samples run out.
  if (counts.samples > kMaxReplaySamples) {
    throw InputError(at(name, "line 2: the header says " + std::to_string(counts.samples) +
                                  " samples; a replay holds at most " + std::to_string(kMaxReplaySamples) +
                                  ": corrupt"));
  }
  const auto lines = static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  r.samples.reserve(static_cast<std::size_t>(std::min(counts.samples, lines)));

  std::vector<replay_values::Column> cols(kColumns + r.header.controls.size());
  while (!blocks.at_end()) {
    const Block b = blocks.next(kReplayBlock, "a block of samples");
    for (const auto& line : b.lines) {
      if (line.text.starts_with(kPause)) {
        r.pauses.push_back(parse_pause(line, static_cast<long>(r.samples.size()), name));
        continue;
      }
      if (line.text.starts_with(kPoseAge)) {
        r.pose_ages.push_back(parse_pose_age(line, static_cast<long>(r.samples.size()), name));
        continue;
      }
      if (static_cast<long>(r.samples.size()) == counts.samples) {
        throw InputError(at(name, where(line) + ": more samples than the header's " +
                                      std::to_string(counts.samples)));
      }
      r.samples.push_back(parse_sample(line, cols, r.header.controls, name));
    }
    if (b.count != static_cast<long>(r.samples.size())) {
      throw InputError(at(name, "line " + std::to_string(blocks.line_number()) + ": the check line counts " +
                                    std::to_string(b.count) + " samples so far, the file has " +
                                    std::to_string(r.samples.size()) + ": corrupt"));
    }
  }
  if (static_cast<long>(r.samples.size()) != counts.samples) {
    throw InputError(at(name, "byte " + std::to_string(text.size()) + " (after line " +
                                  std::to_string(blocks.line_number()) + "): the file ends after " +
                                  std::to_string(r.samples.size()) + " of the header's " +
                                  std::to_string(counts.samples) + " samples: truncated"));
  }
  if (r.steps() != counts.steps) {
    throw InputError(at(name, "line 2: the header says " + std::to_string(counts.steps) +
                                  " steps, the file has " + std::to_string(r.steps()) +
                                  " valid samples: corrupt"));
  }
  r.signature = std::string(signed_text.signature);
  return r;
}

std::string read_replay_text(const std::string& path) {
  // A missing file keeps the message it always had; anything else is read_file's to refuse.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(at(escaped(path, 200), std::string("cannot open the replay: ") + std::strerror(errno)));
  return read_file(path, kMaxReplayFileBytes, "replay");
}

Replay load_replay(const std::string& path) { return decode_replay(read_replay_text(path), escaped(path, 200)); }

void save_replay(const Replay& replay, const std::string& path,
                 const std::function<std::string(std::string_view)>& sign) {
  std::string text = encode_replay(replay);
  if (sign) text += signature_line(sign(text));
  write_file_atomically(path, text, "replay");
}

}  // namespace pourlab::task
