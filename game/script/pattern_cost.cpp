// The worst-case bound of one pattern call (pattern_cost.hpp derives it).
#include "script/pattern_cost.hpp"

#include <cmath>
#include <cstring>

namespace pourlab::script {

namespace {

// Lua's "special characters": a pattern without any is searched for as plain text.
bool has_specials(std::string_view p) {
  return p.find_first_of("^$*+?.([%-") != std::string_view::npos;
}

// Index just past the set starting at p[i] == '[' (Lua's classEnd). Tolerates malformed
// sets by stopping at the end.
std::size_t skip_set(std::string_view p, std::size_t i) {
  ++i;  // past '['
  if (i < p.size() && p[i] == '^') ++i;
  do {  // the first character after '[' or '[^' is literal, even ']'
    if (i >= p.size()) return p.size();
    if (p[i++] == '%' && i < p.size()) ++i;
  } while (i < p.size() && p[i] != ']');
  return i < p.size() ? i + 1 : p.size();
}

}  // namespace

PatternCost pattern_cost(std::string_view p, std::size_t subject_length, bool anchor_allowed,
                         bool plain) {
  PatternCost cost;
  const double n = static_cast<double>(subject_length);
  if (plain || !has_specials(p)) {
    cost.steps = (n + 1) * static_cast<double>(p.size() + 1);
    return cost;
  }
  std::size_t i = 0;
  if (anchor_allowed && !p.empty() && p[0] == '^') {
    cost.anchored = true;
    i = 1;
  }
  int q = 0;
  int opt = 0;
  bool last_is_quantified = false;  // the last item was x*, x+ or x- (only ')' since)
  while (i < p.size()) {
    const char c = p[i];
    if (c == '(' || c == ')') {
      ++i;
      if (c == '(') last_is_quantified = false;
      continue;
    }
    if (c == '$' && i + 1 == p.size()) {
      last_is_quantified = false;
      ++i;
      continue;
    }
    last_is_quantified = false;
    if (c == '%' && i + 1 < p.size()) {
      const char d = p[i + 1];
      if (d == 'b') {  // %bxy: scans for the balance, up to n per attempt
        ++q;
        i += 4;
        continue;
      }
      if (d == 'f') {  // %f[set]: a frontier, one comparison
        i += 2;
        if (i < p.size() && p[i] == '[') i = skip_set(p, i);
        continue;
      }
      if (d >= '0' && d <= '9') {  // back-reference: compares up to n characters
        ++q;
        i += 2;
        continue;
      }
      i += 2;  // %a, %d, %., ...
    } else if (c == '[') {
      i = skip_set(p, i);
    } else {
      ++i;  // '.', or a literal
    }
    // The single-character class just read may carry a quantifier.
    if (i < p.size()) {
      const char m = p[i];
      if (m == '*' || m == '+' || m == '-') {
        ++q;
        ++i;
        last_is_quantified = true;
      } else if (m == '?') {
        ++opt;
        ++i;
      }
    }
  }
  if (last_is_quantified) --q;  // a trailing x*, x+, x- stops at its first success
  cost.backtracking_items = q;
  cost.optional_items = opt;
  // (q + 1) * C(n + q, q) * 2^o per start, in doubles (overflow goes to infinity, which
  // is simply "over the cap").
  double per_start = static_cast<double>(q + 1);
  for (int k = 1; k <= q; ++k) per_start *= (n + k) / k;
  per_start *= std::pow(2.0, opt);
  const double starts = cost.anchored ? 1.0 : n + 1;
  cost.steps = starts * per_start + n;
  return cost;
}

}  // namespace pourlab::script
