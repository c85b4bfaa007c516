// The sandbox's path rule (sandbox_path.hpp).
#include "script/sandbox_path.hpp"

namespace pourlab::script {
namespace {

// Why `name` is not a plain relative name, or "".
std::string lexical_problem(std::string_view name) {
  if (name.empty()) return "is empty";
  if (name.size() > kMaxScriptPathChars)
    return "is " + std::to_string(name.size()) + " characters long, over the limit of " +
           std::to_string(kMaxScriptPathChars);
  for (char c : name) {
    if (c == '\0') return "holds a NUL byte";
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "holds a control character";
    if (c == '\\') return "holds a backslash (use '/')";
    if (c == ':') return "holds ':' (no schemes, devices or drive letters: a relative path such as meshes/cup.obj)";
  }
  if (name.front() == '/') return "is absolute (a relative path such as meshes/cup.obj)";
  for (const auto& part : std::filesystem::path(name))
    if (part == "..") return "holds '..'";
  return {};
}

bool inside(const std::filesystem::path& file, const std::filesystem::path& root) {
  const auto rel = file.lexically_relative(root);
  return !rel.empty() && *rel.begin() != ".." && rel != ".";
}

}  // namespace

ScriptPath resolve_script_path(std::string_view name, const std::vector<std::filesystem::path>& folders) {
  ScriptPath out;
  out.refused = lexical_problem(name);
  if (!out.refused.empty() || folders.empty()) {
    if (out.refused.empty()) out.refused = "names a file, but this script may name none";
    return out;
  }
  const std::filesystem::path rel(name);
  out.file = folders.front() / rel;
  for (const auto& folder : folders) {
    std::error_code ec;
    const auto candidate = folder / rel;
    if (!std::filesystem::exists(candidate, ec)) continue;  // a dangling link counts as missing
    const auto real = std::filesystem::canonical(candidate, ec);
    if (ec) continue;
    out.found = true;
    out.file = real;
    for (const auto& root : folders) {
      const auto real_root = std::filesystem::weakly_canonical(root, ec);
      if (!ec && inside(real, real_root)) return out;
    }
    out.refused = "leads outside " + folder.filename().string() + "/ (through a symbolic link)";
    return out;
  }
  return out;
}

}  // namespace pourlab::script
