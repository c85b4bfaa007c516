#pragma once
// Replays in tests: a header as a session of catch.lua at 120 steps/s writes it; editing a
// replay's text: one line replaced with its block's check line made right
// again, so the reader judges the line itself and not the checksum; and the reader's message.
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "task/replay_file.hpp"

namespace pourlab::task::test {

/// A session's header: catch.lua, 1/120 s steps, `input` at the controls, a score of 50.
inline ReplayHeader header(const std::string& input) {
  ReplayHeader h;
  h.engine = "0.1.0";
  h.task_file = "scripts/tasks/catch.lua";
  h.input = input;
  h.dt = 1.0 / 120.0;
  h.result = {{"score", 50}};
  return h;
}

/// `text` (one block of samples after the header) with the first `from` replaced by `to`
/// and the last check line's hash recomputed (FNV-1a 64 of the block, as encode_replay).
inline std::string with_line_replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) return "no '" + from + "' in the text";
  text.replace(at, from.size(), to);
  const auto block = text.find('\n', text.find("check 0 ")) + 1;
  const auto check = text.rfind("check ");
  const std::string body = text.substr(block, check - block);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : body) h = (h ^ c) * 0x100000001b3ULL;
  const std::string count = text.substr(check + 6, text.find(' ', check + 6) - check - 6);
  return text.substr(0, block) + body + "check " + count + " " + hex64(h) + "\n";
}

/// The reader's InputError message for `text`, or "" when it reads the text.
inline std::string decode_error(const std::string& text, const std::string& name) {
  try {
    decode_replay(text, name);
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

}  // namespace pourlab::task::test
