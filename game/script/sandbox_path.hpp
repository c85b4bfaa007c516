#pragma once
// The one rule for every file a task script names -- a mesh in a vessel's shape, a module
// it requires, anything later (docs/sandbox.md, "Files a task names"). A name is relative,
// plain (no "..", no ':' -- so no scheme such as "file:" and no trick such as
// "/sys/devices/pci0000:00/../../.." --, no NUL or other control character, no backslash,
// at most kMaxScriptPathChars) and, once every symbolic link in it is resolved, lies inside
// one of the folders the caller allows. Nothing here opens the file: the caller reads it with
// core/file_io.hpp's read_file under its cap.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace pourlab::script {

inline constexpr std::size_t kMaxScriptPathChars = 255;

struct ScriptPath {
  std::filesystem::path file;  // what to open: the resolved path (or, when not found, folders[0] / name)
  bool found = false;          // the name exists in one of the folders
  std::string refused;         // why the name breaks the rule ("holds '..'"); empty when it does not
};

/// Looks `name` up in `folders`, in order (the first where it exists wins), and checks it
/// against the rule above; every folder is also a root the resolved file may lie in.
ScriptPath resolve_script_path(std::string_view name, const std::vector<std::filesystem::path>& folders);

}  // namespace pourlab::script
