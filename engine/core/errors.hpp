#pragma once
// Errors that reach a user. Every bad input -- a script, a mesh, a replay file, a tracker
// byte, a command-line argument -- becomes an InputError whose message names what and where
// ("scripts/tasks/catch.lua:42: ...", "session.replay: byte 1032: ..."). The command line
// turns it into one line on stderr and exit code 2 (docs/conventions.md).
//
// The one hierarchy: a part's own error for bad input derives from InputError
// (geometry::GeometryError, liquid::LiquidError, script::ScriptError), so it reaches the
// command line as exit 2 without being caught and rethrown on the way. What is not the
// caller's fault -- a device that stops answering (tracker::SerialError, ProtocolError), a GL
// context that cannot be made (render::RenderError) -- stays a std::runtime_error: exit 1.
#include <stdexcept>
#include <string>

namespace pourlab {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file that could not be written although the path was a fine one: a full disk,
/// /dev/full, an I/O error. Not the user's input but a failure, so the command line exits 1
/// (docs/conventions.md); it is an InputError so that every place that shows an InputError's
/// one line shows this one too.
class WriteError : public InputError {
 public:
  using InputError::InputError;
};

/// "where: what" -- the one shape every message takes.
inline std::string at(const std::string& where, const std::string& what) {
  return where.empty() ? what : where + ": " + what;
}

}  // namespace pourlab
