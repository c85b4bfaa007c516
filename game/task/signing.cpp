// Signing records with the installation's key (signing.hpp).
#include "task/signing.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/digest.hpp"
#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/text_quote.hpp"

namespace pourlab::task {
namespace {

constexpr std::string_view kAlgorithm = "hmac-sha256";
constexpr std::size_t kSecretBytes = 32;

std::string where(const std::filesystem::path& path) { return "signing key " + quote(path.string(), 200); }

std::string to_hex(std::string_view bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : bytes) {
    out += digits[c >> 4];
    out += digits[c & 15];
  }
  return out;
}

bool is_lower_hex(std::string_view s) { return s.find_first_not_of("0123456789abcdef") == std::string_view::npos; }

SigningKey key_of(std::string secret) {
  SigningKey k;
  k.id = sha256_hex(secret).substr(0, 16);
  k.secret = std::move(secret);
  return k;
}

SigningKey parse_key(const std::string& text, const std::filesystem::path& path) {
  std::string_view hex = text;
  if (hex.ends_with('\n')) hex.remove_suffix(1);
  if (hex.size() != 2 * kSecretBytes || !is_lower_hex(hex))
    throw InputError(at(where(path), "is not a pourlab signing key (64 lowercase hex digits); move it away "
                                     "and a new key is made, but files signed with the old one then have an "
                                     "unknown key"));
  std::string secret;
  for (std::size_t i = 0; i < hex.size(); i += 2)
    secret += static_cast<char>(std::stoi(std::string(hex.substr(i, 2)), nullptr, 16));
  return key_of(std::move(secret));
}

// Writes a new key whole into a temporary file beside it, then links it into place: link()
// fails if the name exists, so two first runs at once cannot each make their own, and the
// loser finds the winner's file complete (created with O_EXCL and then written, a loser
// could read it empty in between: three `play --trainee` at once on a fresh machine did).
// Returns false when the file already exists.
bool create_key_file(const std::filesystem::path& path, const std::string& text) {
  std::string tmp = path.string() + ".new-XXXXXX";
  const int fd = ::mkostemp(tmp.data(), O_CLOEXEC);
  if (fd < 0) throw InputError(at(where(path), std::string("cannot create: ") + std::strerror(errno)));
  const bool ok = ::fchmod(fd, 0600) == 0 &&
                  ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  const int saved = errno;
  if (::close(fd) != 0 || !ok) {
    ::unlink(tmp.c_str());
    throw InputError(at(where(path), std::string("cannot write: ") + std::strerror(ok ? errno : saved)));
  }
  const int linked = ::link(tmp.c_str(), path.c_str());
  const int link_errno = errno;
  ::unlink(tmp.c_str());
  if (linked == 0) return true;
  if (link_errno == EEXIST) return false;
  throw InputError(at(where(path), std::string("cannot create: ") + std::strerror(link_errno)));
}

}  // namespace

std::filesystem::path signing_key_path() {
  if (const char* f = std::getenv("POURLAB_KEY_FILE"); f && *f) return f;
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path base =
      xdg && *xdg ? std::filesystem::path(xdg) : std::filesystem::path(home && *home ? home : ".") / ".config";
  return base / "pourlab" / "signing.key";
}

SigningKey load_or_create_key(const std::filesystem::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) throw InputError(at(where(path), std::string("cannot stat: ") + std::strerror(errno)));
    const auto folder = path.parent_path();
    if (!folder.empty() && !std::filesystem::exists(folder)) {
      std::error_code ec;
      std::filesystem::create_directories(folder, ec);
      if (ec) throw InputError(at(where(path), "cannot make its folder: " + ec.message()));
      std::filesystem::permissions(folder, std::filesystem::perms::owner_all, ec);
    }
    const std::string text = to_hex(random_bytes(kSecretBytes)) + "\n";
    if (create_key_file(path, text)) return parse_key(text, path);
  }
  return parse_key(read_file(path, 4096, "signing key"), path);
}

std::optional<SigningKey> load_key(const std::filesystem::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 && errno == ENOENT) return std::nullopt;
  return parse_key(read_file(path, 4096, "signing key"), path);
}

std::string sign(const SigningKey& key, std::string_view content) {
  return std::string(kAlgorithm) + " " + key.id + " " + hmac_sha256_hex(key.secret, content);
}

SignatureCheck verify(const std::optional<SigningKey>& key, std::string_view content, std::string_view signature) {
  // "hmac-sha256 KEYID HMAC": anything else is no signature at all.
  const auto a = signature.find(' ');
  if (a == std::string_view::npos || signature.substr(0, a) != kAlgorithm) return SignatureCheck::invalid;
  const auto b = signature.find(' ', a + 1);
  if (b == std::string_view::npos) return SignatureCheck::invalid;
  const std::string_view id = signature.substr(a + 1, b - a - 1), mac = signature.substr(b + 1);
  if (id.size() != 16 || !is_lower_hex(id) || mac.size() != 64 || !is_lower_hex(mac)) return SignatureCheck::invalid;
  if (!key || id != key->id) return SignatureCheck::unknown_key;
  return digests_equal(mac, hmac_sha256_hex(key->secret, content)) ? SignatureCheck::valid : SignatureCheck::invalid;
}

nlohmann::json signed_json(SignatureCheck check) {
  switch (check) {
    case SignatureCheck::valid: return true;
    case SignatureCheck::invalid: return false;
    case SignatureCheck::unknown_key: return "unknown key";
  }
  return false;
}

std::string signed_text(SignatureCheck check) {
  switch (check) {
    case SignatureCheck::valid: return "signed: yes, by this installation's key (unchanged since it was written)";
    case SignatureCheck::invalid: return "signed: no (unsigned, or changed since it was signed)";
    case SignatureCheck::unknown_key: return "signed: unknown key (signed by another installation; cannot tell)";
  }
  return "signed: no";
}

}  // namespace pourlab::task
