#include "hostile_mutator.hpp"

#include <algorithm>
#include <cctype>
#include <functional>

namespace vleader::fuzz {

std::uint64_t Rng::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::size_t Rng::below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }

namespace {

struct Span {
  std::size_t begin, end;
};

// Numbers a loader must refuse or accept without harm: not finite, beyond any range, at the
// edges of doubles and integers, zero, negative, and the YAML spellings that are not plain numbers.
const std::vector<std::string> kHostileNumbers = {
    ".nan", ".NaN", "nan", ".inf", "-.inf", "+.inf", "1e308", "1e309", "-1e308", "2e154", "1e9", "-1e9",
    "1e6", "-1e6", "1e5", "0", "-0", "-1", "0.0", "1e-300", "4.9e-324", "1e-6", "99999999999999999999",
    "-9223372036854775809", "2147483648", "0x10", "0o7", "1_000", "1,5", "+1", ".5", "5.", "1e", "--1",
    "1e+", "3.14159265358979323846264338327950288"};

// Values of the wrong type, and scalars YAML reads in surprising ways.
const std::vector<std::string> kWrongTypes = {
    "\"1.0\"", "'2'", "true", "no", "~", "null", "", "[]", "{}", "[1, 2]", "{x: 1}", "far", "\"\xC3\xA9\xE2\x88\x9E\"",
    "!!str 3", "!!float 1", "!!binary aGVsbG8=", "&x 1", "*undefined", "[[1, 2, 3]]", "{p: 1, q: 2}", "- 1",
    "? complex", "|\n  block text", "\"\\u0000\"", "\"a\\tb\"", "!<tag:yaml.org,2002:int> 1"};

// Bytes a text file should not hold: NUL and other controls, DEL, invalid UTF-8, a byte-order
// mark in the middle, right-to-left override, tabs, a lone carriage return, YAML directives.
const std::vector<std::string> kHostileBytes = {
    std::string(1, '\0'), "\x01", "\x1b[31m", "\x7f", "\xff\xfe", "\xc3", "\xef\xbb\xbf", "\xe2\x80\xae",
    "\t", "\r", "\xf0\x9f\x9a\x81", "%YAML 1.2\n---\n", "\n---\n", "\n...\n", "&", "*", "!", "|", ">", "@",
    "`", "%", "\"", "'", "{", "}", "[", "]", ",", ":", "#", "- "};

bool isKeyChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Which bytes lie in a comment: from a '#' at a line start or after a blank to the line end
// (quoted '#' aside: good enough to keep mutations out of the shipped files' comments).
std::vector<bool> commentMask(const std::string& t) {
  std::vector<bool> mask(t.size(), false);
  bool in = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '\n') in = false;
    if (t[i] == '#' && (i == 0 || t[i - 1] == ' ' || t[i - 1] == '\n')) in = true;
    mask[i] = in;
  }
  return mask;
}

std::vector<Span> numberSpans(const std::string& t) {
  const auto comment = commentMask(t);
  std::vector<Span> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool starts = std::isdigit(static_cast<unsigned char>(t[i])) ||
                        (t[i] == '-' && i + 1 < t.size() && std::isdigit(static_cast<unsigned char>(t[i + 1])));
    if (!starts || (i > 0 && std::string(" [,:{").find(t[i - 1]) == std::string::npos)) continue;
    std::size_t e = i + 1;
    while (e < t.size() && std::string("0123456789.eE+-").find(t[e]) != std::string::npos) ++e;
    if ((e == t.size() || std::string(" ,]}\n\r#").find(t[e]) != std::string::npos) && !comment[i])
      out.push_back({i, e});
    i = e;
  }
  return out;
}

// `key:` followed by a blank, a line end or the end: the key's span (without the colon).
std::vector<Span> keySpans(const std::string& t) {
  const auto comment = commentMask(t);
  std::vector<Span> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!isKeyChar(t[i]) || (i > 0 && isKeyChar(t[i - 1]))) continue;
    std::size_t e = i;
    while (e < t.size() && isKeyChar(t[e])) ++e;
    const bool colon = e < t.size() && t[e] == ':' && (e + 1 == t.size() || t[e + 1] == ' ' || t[e + 1] == '\n');
    if (colon && !comment[i]) out.push_back({i, e});
    i = e;
  }
  return out;
}

// The end of the value that starts at `pos`: brackets are skipped whole, a line end, a comment or
// a separator at depth 0 ends it.
std::size_t valueEnd(const std::string& t, std::size_t pos) {
  int depth = 0;
  for (std::size_t i = pos; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '[' || c == '{') ++depth;
    if ((c == ']' || c == '}') && depth-- == 0) return i;
    if (depth == 0 && (c == ',' || c == '\n' || (c == '#' && i > pos && t[i - 1] == ' '))) return i;
  }
  return t.size();
}

std::size_t valueBegin(const std::string& t, const Span& key) {
  std::size_t b = key.end + 1;
  while (b < t.size() && t[b] == ' ') ++b;
  return b;
}

std::vector<Span> lineSpans(const std::string& t) {
  std::vector<Span> out;
  for (std::size_t b = 0; b < t.size();) {
    const std::size_t e = std::min(t.find('\n', b), t.size());
    if (e > b) out.push_back({b, std::min(e + 1, t.size())});
    b = e + 1;
  }
  return out;
}

using Mutation = std::function<bool(std::string&, Rng&, std::string&)>;

// One of `spans` at random; false when there is none (the mutation does not apply).
bool pickOne(const std::vector<Span>& spans, Rng& rng, Span& out) {
  if (spans.empty()) return false;
  out = rng.pick(spans);
  return true;
}

bool replaceNumber(std::string& t, Rng& rng, std::string& what) {
  Span s{};
  if (!pickOne(numberSpans(t), rng, s)) return false;
  const std::string& v = rng.below(4) == 0 ? rng.pick(kWrongTypes) : rng.pick(kHostileNumbers);
  what = "number at " + std::to_string(s.begin) + " -> '" + v + "'";
  t.replace(s.begin, s.end - s.begin, v);
  return true;
}

bool replaceValue(std::string& t, Rng& rng, std::string& what) {
  Span k{};
  if (!pickOne(keySpans(t), rng, k)) return false;
  const std::size_t b = valueBegin(t, k);
  const std::size_t e = valueEnd(t, b);
  const std::string& v = rng.pick(kWrongTypes);
  what = "value of '" + t.substr(k.begin, k.end - k.begin) + "' -> '" + v + "'";
  t.replace(b, e - b, v);
  return true;
}

bool deleteKey(std::string& t, Rng& rng, std::string& what) {
  Span k{};
  if (!pickOne(keySpans(t), rng, k)) return false;
  std::size_t e = valueEnd(t, valueBegin(t, k));
  if (e < t.size() && t[e] == ',') {
    ++e;
    while (e < t.size() && t[e] == ' ') ++e;
  }
  what = "deleted key '" + t.substr(k.begin, k.end - k.begin) + "'";
  t.erase(k.begin, e - k.begin);
  return true;
}

bool duplicateKey(std::string& t, Rng& rng, std::string& what) {
  Span k{};
  if (!pickOne(keySpans(t), rng, k)) return false;
  const std::size_t e = valueEnd(t, valueBegin(t, k));
  const std::string pair = t.substr(k.begin, e - k.begin);
  const bool flow = e < t.size() && t[e] != '\n';
  what = "duplicated key '" + t.substr(k.begin, k.end - k.begin) + "'";
  if (flow) {
    t.insert(e, ", " + pair);
  } else {
    const std::size_t line = t.rfind('\n', k.begin);
    const std::size_t from = line == std::string::npos ? 0 : line + 1;
    t.insert(e, "\n" + t.substr(from, k.begin - from) + pair);
  }
  return true;
}

bool renameKey(std::string& t, Rng& rng, std::string& what) {
  Span k{};
  if (!pickOne(keySpans(t), rng, k)) return false;
  const std::string old = t.substr(k.begin, k.end - k.begin);
  const std::vector<std::string> names = {old + "s", old.substr(1), "\xC3\xA9" + old, "\"\"", "\"" + old + " \"",
                                          std::string(300, 'k'), old + "\x01", "[a, b]", "{k: v}", "? " + old};
  const std::string& n = rng.pick(names);
  what = "key '" + old + "' -> '" + n + "'";
  t.replace(k.begin, k.end - k.begin, n);
  return true;
}

bool duplicateLines(std::string& t, Rng& rng, std::string& what) {
  Span l{};
  if (!pickOne(lineSpans(t), rng, l)) return false;
  const std::size_t copies = rng.pick(std::vector<std::size_t>{1, 2, 150, 20000});
  std::string line = t.substr(l.begin, l.end - l.begin);
  if (line.back() != '\n') line += '\n';
  std::string block;
  for (std::size_t i = 0; i < copies && block.size() < (std::size_t(1) << 20); ++i) block += line;
  what = "line at " + std::to_string(l.begin) + " repeated " + std::to_string(copies) + "x";
  t.insert(l.end, block);
  return true;
}

bool deleteLine(std::string& t, Rng& rng, std::string& what) {
  Span l{};
  if (!pickOne(lineSpans(t), rng, l)) return false;
  what = "deleted line at " + std::to_string(l.begin);
  t.erase(l.begin, l.end - l.begin);
  return true;
}

// A list made huge: its items repeated up to a few MiB (waypoints, vertices, weights, views ...).
bool hugeList(std::string& t, Rng& rng, std::string& what) {
  const auto comment = commentMask(t);
  std::vector<std::size_t> opens;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] == '[' && !comment[i]) opens.push_back(i);
  if (opens.empty()) return false;
  const std::size_t b = rng.pick(opens) + 1;
  const std::size_t e = valueEnd(t, b);
  if (e >= t.size() || t[e] != ']' || e == b) return false;
  const std::string items = t.substr(b, e - b);
  const std::size_t want = rng.pick(std::vector<std::size_t>{101, 10001, 100001, 1000000});
  const std::size_t n = std::min(want, (std::size_t(1) << 20) / (items.size() + 2) + 1);
  std::string list = items;
  for (std::size_t i = 1; i < n; ++i) list += ", " + items;
  what = "list at " + std::to_string(b) + " repeated " + std::to_string(n) + "x";
  t.replace(b, e - b, list);
  return true;
}

// A value nested far deeper than any file needs (yaml-cpp refuses beyond 2000 levels).
bool deepNesting(std::string& t, Rng& rng, std::string& what) {
  Span s{};
  if (!pickOne(numberSpans(t), rng, s)) return false;
  const std::size_t depth = rng.pick(std::vector<std::size_t>{64, 1000, 1990, 2100, 100000});
  const bool maps = rng.below(2) == 0;
  std::string v;
  for (std::size_t i = 0; i < depth; ++i) v += maps ? "{a: " : "[";
  v += "1";
  for (std::size_t i = 0; i < depth; ++i) v += maps ? "}" : "]";
  what = std::string(maps ? "mappings" : "lists") + " nested " + std::to_string(depth) + " deep at " +
         std::to_string(s.begin);
  t.replace(s.begin, s.end - s.begin, v);
  return true;
}

// Anchors and aliases whose expansion would be 10^9 numbers ("billion laughs").
bool aliasBomb(std::string& t, Rng& rng, std::string& what) {
  Span s{};
  if (!pickOne(numberSpans(t), rng, s)) return false;
  std::string v = "[&l0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]";
  for (int level = 1; level < 9; ++level) {
    const std::string ref = "*l" + std::to_string(level - 1);
    v += ", &l" + std::to_string(level) + " [" + ref;
    for (int i = 1; i < 10; ++i) v += ", " + ref;
    v += "]";
  }
  v += "]";
  what = "alias bomb at " + std::to_string(s.begin);
  t.replace(s.begin, s.end - s.begin, v);
  return true;
}

bool insertBytes(std::string& t, Rng& rng, std::string& what) {
  const std::size_t at = rng.below(t.size() + 1);
  const std::string& b = rng.pick(kHostileBytes);
  what = "inserted " + std::to_string(b.size()) + " hostile byte(s) at " + std::to_string(at);
  t.insert(at, b);
  return true;
}

bool truncate(std::string& t, Rng& rng, std::string& what) {
  const std::size_t at = rng.below(t.size() + 1);
  what = "truncated at " + std::to_string(at);
  t.resize(at);
  return true;
}

// Whole-file changes that a loader must take in its stride or refuse cleanly.
bool reshape(std::string& t, Rng& rng, std::string& what) {
  switch (rng.below(4)) {
    case 0:
      what = "CRLF line ends";
      for (std::size_t i = t.find('\n'); i != std::string::npos; i = t.find('\n', i + 2)) t.insert(i, "\r");
      return true;
    case 1:
      what = "tab indentation";
      for (std::size_t i = t.find("\n  "); i != std::string::npos; i = t.find("\n  ", i + 1)) t.replace(i, 3, "\n\t");
      return true;
    case 2:
      what = "a 100 kB line";
      t.insert(0, "description: \"" + std::string(100000, 'x') + "\"\n");
      return true;
    default:
      what = "emptied";
      t = rng.below(2) == 0 ? "" : "# nothing\n";
      return true;
  }
}

}  // namespace

Variant mutate(const std::string& text, Rng& rng) {
  // Weighted: the structural and type mutations reach the loader's checks, the byte-level
  // ones mostly its parser.
  static const std::vector<Mutation> kMutations = {
      replaceNumber, replaceNumber, replaceNumber, replaceValue, replaceValue, deleteKey,   deleteKey,
      duplicateKey,  renameKey,     duplicateLines, deleteLine,  hugeList,     deepNesting, aliasBomb,
      insertBytes,   truncate,      reshape};
  Variant v{text, ""};
  const std::size_t count = 1 + rng.below(3);
  for (std::size_t i = 0; i < count; ++i) {
    std::string what;
    for (int attempt = 0; attempt < 8; ++attempt)
      if (rng.pick(kMutations)(v.text, rng, what)) break;
    v.what += (v.what.empty() ? "" : "; ") + what;
  }
  return v;
}

}  // namespace vleader::fuzz
