// The data folder's lookup (data_dir.hpp; docs/install.md).
#include "task/data_dir.hpp"

#include <cstdlib>
#include <system_error>

#include "core/errors.hpp"
#include "core/text_quote.hpp"

// The path from the installed bin/ to the data folder (CMAKE_INSTALL_BINDIR to
// CMAKE_INSTALL_DATADIR/pourlab), set by game/task/CMakeLists.txt.
#ifndef POURLAB_DATA_FROM_BIN
#error "POURLAB_DATA_FROM_BIN is set by game/task/CMakeLists.txt"
#endif

namespace pourlab::task {
namespace {

bool has_scripts(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir / "scripts", ec);
}

}  // namespace

std::filesystem::path find_data_dir(const char* env, const std::filesystem::path& exe) {
  if (env != nullptr && *env != '\0') {
    const std::filesystem::path dir(env);
    if (has_scripts(dir)) return dir;
    throw InputError("POURLAB_DATA=" + quote(dir.string(), 200) +
                     ": not a Pourlab data folder (it has no scripts/); unset it or name the folder holding scripts/ and assets/");
  }
  const std::filesystem::path dir = (exe.parent_path() / POURLAB_DATA_FROM_BIN).lexically_normal();
  if (has_scripts(dir)) return dir;
  throw InputError("no Pourlab data folder: looked in " + quote(dir.string(), 200) +
                   " (beside the binary) with POURLAB_DATA unset; set POURLAB_DATA to the folder holding scripts/ and assets/");
}

std::filesystem::path data_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const char* env = std::getenv("POURLAB_DATA");
  if (ec && (env == nullptr || *env == '\0'))
    throw InputError("no Pourlab data folder: /proc/self/exe is unreadable (" + ec.message() +
                     ") and POURLAB_DATA is unset; set POURLAB_DATA to the folder holding scripts/ and assets/");
  return find_data_dir(env, exe);
}

std::filesystem::path resolve_task(const std::filesystem::path& named) {
  std::error_code ec;
  if (named.empty() || named.has_parent_path() || named.has_extension() || std::filesystem::exists(named, ec))
    return named;
  const std::filesystem::path shipped = data_dir() / "scripts" / "tasks" / (named.string() + ".lua");
  return std::filesystem::is_regular_file(shipped, ec) ? shipped : named;
}

}  // namespace pourlab::task
