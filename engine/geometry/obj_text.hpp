#pragma once
// The strict check of an OBJ file's text before the OBJ reader sees it (docs/geometry.md,
// "OBJ files"): every statement is one Pourlab knows, every number is a whole finite token
// ("v 2,5 0 0", "v nan" and junk are errors, not 2 and 0), every face index refers to a
// vertex the file defines (a face index past the list or a negative one reaching before the
// first vertex would otherwise be read out of bounds), and the counts stay under the caps
// below. Errors are GeometryError "FILE:LINE: what".
#include <cstddef>
#include <string>
#include <string_view>

namespace pourlab::geometry {

/// Caps on what one OBJ file may hold (docs/conventions.md, "Files"). A 1e6-face mesh is
/// well inside them; the file itself is capped at kMaxMeshFileBytes.
inline constexpr std::size_t kMaxObjVertices = 4'000'000;
inline constexpr std::size_t kMaxObjFaces = 4'000'000;       // triangles after splitting polygons
inline constexpr std::size_t kMaxObjFaceCorners = 4096;      // corners of one polygon (f ...)

/// Throws GeometryError naming `file` and the line of the first problem in `text`.
void check_obj_text(std::string_view text, const std::string& file);

}  // namespace pourlab::geometry
