// 16-bit PCM WAV (RIFF/WAVE, one channel) and the check of a path before a session writes one.
#include <algorithm>
#include <cmath>
#include <system_error>

#include "audio/audio.hpp"
#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/text_quote.hpp"

namespace pourlab::audio {

std::int16_t to_pcm16(float x) {
  const float scaled = std::nearbyint(std::clamp(x, -1.0f, 1.0f) * 32767.0f);
  return static_cast<std::int16_t>(scaled);
}

namespace {
void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put_u16(std::string& s, std::uint16_t v) {
  s.push_back(static_cast<char>(v & 0xff));
  s.push_back(static_cast<char>(v >> 8));
}
}  // namespace

std::string encode_wav(std::span<const std::int16_t> samples, int sample_rate) {
  // The canonical 44-byte header: RIFF size, "fmt " (PCM = 1, 1 channel, rate, byte rate,
  // block align 2, 16 bits), "data" size; then the samples little-endian.
  const auto data_bytes = static_cast<std::uint32_t>(samples.size() * 2);
  std::string s;
  s.reserve(44 + data_bytes);
  s += "RIFF";
  put_u32(s, 36 + data_bytes);
  s += "WAVEfmt ";
  put_u32(s, 16);
  put_u16(s, 1);
  put_u16(s, 1);
  put_u32(s, static_cast<std::uint32_t>(sample_rate));
  put_u32(s, static_cast<std::uint32_t>(sample_rate) * 2);
  put_u16(s, 2);
  put_u16(s, 16);
  s += "data";
  put_u32(s, data_bytes);
  for (const std::int16_t x : samples) put_u16(s, static_cast<std::uint16_t>(x));
  return s;
}

void check_wav_path(const std::filesystem::path& path, const std::string& option) {
  const std::string where = option + " " + quote(path.string(), 200);
  if (path.empty()) throw InputError(option + ": needs a file name (FILE.wav)");
  std::error_code ec;
  const std::filesystem::path parent = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent, ec))
    throw InputError(at(where, "the folder " + quote(parent.string(), 200) + " does not exist"));
  const auto link = std::filesystem::symlink_status(path, ec);
  if (std::filesystem::is_symlink(link)) throw InputError(at(where, "is a symlink; give a regular file's path"));
  const std::string reason = not_regular_reason(path);
  if (!reason.empty() && reason != "a character device") throw InputError(at(where, "is " + reason + ", not a file"));
}

}  // namespace pourlab::audio
