#pragma once
// A conservative bound on the work of one Lua pattern call, computed before the call.
//
// Why: string.find/match/gmatch/gsub run their backtracking matcher inside C, where the
// instruction-count hook never fires, so `("a"):rep(40):find("a*a*a*a*a*a*b")` would hang
// the process with no hook to stop it. We keep the stock matcher (exact Lua semantics) and
// refuse calls whose worst case is over a cap.
//
// The bound (docs/sandbox.md has the derivation). Let n be the subject length from the start
// position, q the number of items that can make the matcher backtrack over the subject -- a
// single-character class with `*`, `+` or `-` that is followed by more pattern, plus every
// `%b` and back-reference `%1`..`%9` (each scans up to n characters per attempt) -- and o the
// number of `?` items (two ways each). For one start position the matcher visits at most one
// node per choice of the q stopping points, which are non-decreasing positions in 0..n:
// C(n + q, q) tuples, and entering each of the q levels scans at most n characters, so the
// work per start is at most (q + 1) * C(n + q, q) * 2^o steps. An unanchored pattern tries
// n + 1 starts. A `*`/`+`/`-` item at the very end (only `)` after it) stops at its first
// success, so it is not counted in q; its scan costs at most n over the whole call, added
// once. A plain search (no special characters, or find's `plain`) costs at most n * m.
#include <cstddef>
#include <string_view>

namespace pourlab::script {

struct PatternCost {
  double steps = 0;  // the bound; may be +infinity
  int backtracking_items = 0;  // q
  int optional_items = 0;      // o
  bool anchored = false;
};

/// `anchor_allowed`: '^' anchors (find, match, gsub; not gmatch). `plain`: find's 4th
/// argument. Malformed patterns get a finite estimate; the stock matcher reports them.
PatternCost pattern_cost(std::string_view pattern, std::size_t subject_length,
                         bool anchor_allowed, bool plain);

}  // namespace pourlab::script
