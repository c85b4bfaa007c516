#pragma once
// Where the installation's data is: the folder that holds scripts/ (tasks/, lib/) and
// assets/ (meshes, the calibration default). The binary never knows the source tree; it
// finds its data from where it runs, so an installed tree or a .deb can live anywhere
// (docs/install.md, "Where the data is"). Looked up in this order:
//   1. $POURLAB_DATA, when set and not empty;
//   2. EXE_DIR/../share/pourlab (the path from bin/ to the data folder the install uses),
//      EXE_DIR being the running binary's folder (/proc/self/exe). The build tree mirrors
//      it: build/share/pourlab/scripts and .../assets link to the source tree's folders,
//      so build/bin/pourlab and the tests find the source scripts the same way.
#include <filesystem>

namespace pourlab::task {

/// The data folder of the running binary. Throws InputError (exit 2), naming where it looked
/// and POURLAB_DATA, when that folder has no scripts/.
std::filesystem::path data_dir();

/// The same lookup from given inputs, so tests need no environment or installed binary:
/// `env` is POURLAB_DATA's value (null when unset), `exe` the binary's path.
std::filesystem::path find_data_dir(const char* env, const std::filesystem::path& exe);

/// A task the user named: the path as given when it names a file, else, for a bare name
/// ("catch"), the shipped exercise data_dir()/scripts/tasks/NAME.lua when it exists;
/// otherwise the path as given (whose error the caller reports as before).
std::filesystem::path resolve_task(const std::filesystem::path& named);

}  // namespace pourlab::task
