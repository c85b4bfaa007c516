// The strict pre-check of OBJ text (obj_text.hpp). The OBJ reader (tinyobjloader) is lenient
// by design: it reads "2,5" as 2, "nan" and junk as 0, and trusts face indices, so an index
// past the vertex list is read out of bounds. Checking the text first keeps its geometry
// (the same triangles for every good file) and makes every bad file a message.
#include "geometry/obj_text.hpp"

#include <charconv>
#include <cstdint>
#include <vector>

#include "core/strict_number.hpp"
#include "core/text_quote.hpp"
#include "geometry/geometry.hpp"

namespace pourlab::geometry {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// Statements of the OBJ format that describe free-form geometry or rendering only; Pourlab
// reads polygons, so a file using them is refused rather than read as something else.
bool is_unsupported_statement(std::string_view k) {
  for (const char* s : {"cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv",
                        "sp", "end", "con", "mg", "lod", "usemap", "maplib", "shadow_obj", "trace_obj", "ctech",
                        "stech", "bevel", "c_interp", "d_interp"})
    if (k == s) return true;
  return false;
}

class Checker {
 public:
  Checker(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  void run() {
    std::size_t pos = 0;
    while (pos < text_.size()) {
      std::size_t end = pos;
      while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
      ++line_;
      statement(text_.substr(pos, end - pos));
      // "\r\n" ends one line, as the reader counts them.
      if (end + 1 < text_.size() && text_[end] == '\r' && text_[end + 1] == '\n') ++end;
      pos = end + 1;
    }
    for (int list = 0; list < 3; ++list)
      if (forward_[list].index > static_cast<std::int64_t>(counts_[list]))
        fail(forward_[list].line, std::string(kListNames[list]) + " index " + std::to_string(forward_[list].index) +
                                      " is past the " + kListNames[list] + " list (the file defines " +
                                      std::to_string(counts_[list]) + ")");
  }

 private:
  static constexpr const char* kListNames[3] = {"vertex", "texture coordinate", "normal"};
  static constexpr const char* kListPlurals[3] = {"vertices", "texture coordinates", "normals"};

  struct Forward {  // the largest positive index beyond what was defined when its face was read
    std::int64_t index = 0;
    std::size_t line = 0;
  };

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw GeometryError(file_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(const std::string& what) const { fail(line_, what); }

  void statement(std::string_view line) {
    for (char c : line)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f)
        fail("holds a control character (an OBJ file is text)");
    const auto tok = tokens_of(line);
    if (tok.empty() || tok[0].front() == '#') return;
    const std::string_view k = tok[0];
    if (k == "v") return numbers(tok, {3, 4, 6, 7}, "a vertex takes x y z (and w, or r g b)", 0);
    if (k == "vt") return numbers(tok, {1, 2, 3}, "a texture coordinate takes u (v w)", 1);
    if (k == "vn") return numbers(tok, {3}, "a normal takes x y z", 2);
    if (k == "vp") return numbers(tok, {1, 2, 3}, "a parameter vertex takes u (v w)", -1);
    if (k == "f") return element(tok, 3, "a face");
    if (k == "l") return element(tok, 2, "a line");
    if (k == "p") return element(tok, 1, "a point");
    // Names and attributes: their text is not geometry. mtllib names a material file that is
    // never opened (materials are unused: obj_mesh.cpp gives the reader none).
    if (k == "o" || k == "g" || k == "s" || k == "usemtl" || k == "mtllib") return;
    if (is_unsupported_statement(k)) fail("the OBJ statement " + quote(k) + " is not supported (polygons only)");
    fail("unknown OBJ statement " + quote(k));
  }

  void numbers(const std::vector<std::string_view>& tok, std::initializer_list<std::size_t> allowed,
               const char* usage, int list) {
    const std::size_t n = tok.size() - 1;
    bool ok = false;
    for (std::size_t a : allowed) ok = ok || n == a;
    if (!ok) fail(std::string(usage) + "; this line has " + std::to_string(n) + " values");
    for (std::size_t i = 1; i < tok.size(); ++i)
      if (!is_double(tok[i])) fail(quote(tok[i]) + " is not a finite number");
    if (list < 0) return;
    if (++counts_[list] > kMaxObjVertices)
      fail("more than " + std::to_string(kMaxObjVertices) + " " + kListPlurals[list] + " (the cap)");
  }

  // "7", "7/2", "7//3", "7/2/3": a vertex index and optional texture and normal indices.
  void element(const std::vector<std::string_view>& tok, std::size_t min_corners, const char* what) {
    const std::size_t n = tok.size() - 1;
    if (n < min_corners)
      fail(std::string(what) + " needs at least " + std::to_string(min_corners) + " vertices; this one has " +
           std::to_string(n));
    if (n > kMaxObjFaceCorners)
      fail(std::string(what) + " has " + std::to_string(n) + " vertices, over the cap of " +
           std::to_string(kMaxObjFaceCorners));
    for (std::size_t i = 1; i < tok.size(); ++i) {
      std::string_view ref = tok[i];
      for (int list = 0; list < 3; ++list) {
        const std::size_t slash = ref.find('/');
        const std::string_view part = ref.substr(0, slash);
        if (list == 0 || !part.empty()) index(part, list, tok[i]);
        if (slash == std::string_view::npos) break;
        if (list == 2) fail(quote(tok[i]) + " is not a vertex reference (v, v/t, v//n or v/t/n)");
        ref.remove_prefix(slash + 1);
      }
    }
    if (tok[0] == "f") {
      faces_ += n - 2;
      if (faces_ > kMaxObjFaces)
        fail("more than " + std::to_string(kMaxObjFaces) + " triangles (the cap)");
    }
  }

  void index(std::string_view part, int list, std::string_view whole) {
    std::int64_t i = 0;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), i);
    if (part.empty() || r.ec != std::errc() || r.ptr != part.data() + part.size())
      fail(quote(whole) + " is not a vertex reference (v, v/t, v//n or v/t/n with whole numbers)");
    const auto have = static_cast<std::int64_t>(counts_[list]);
    if (i == 0) fail(std::string(kListNames[list]) + " index 0 in " + quote(whole) + " (OBJ counts from 1)");
    if (i < 0 && i < -have)
      fail(std::string(kListNames[list]) + " index " + std::to_string(i) + " reaches before the first " +
           kListNames[list] + " (" + std::to_string(have) + " defined so far)");
    if (i > have) {
      if (i > static_cast<std::int64_t>(kMaxObjVertices))
        fail(std::string(kListNames[list]) + " index " + std::to_string(i) + " is past the " + kListNames[list] +
             " list (" + std::to_string(have) + " so far, at most " + std::to_string(kMaxObjVertices) + ")");
      // OBJ allows a face before its vertices: checked once the whole file is read.
      if (i > forward_[list].index) forward_[list] = {i, line_};
    }
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t line_ = 0;
  std::size_t counts_[3] = {0, 0, 0};
  std::size_t faces_ = 0;
  Forward forward_[3];
};

}  // namespace

void check_obj_text(std::string_view text, const std::string& file) { Checker(text, file).run(); }

}  // namespace pourlab::geometry
