#include "io/stl_reader.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

#include "util/errors.hpp"
#include "util/input_file.hpp"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "binary STL is read as little-endian");

namespace hexsmooth {
namespace {

constexpr size_t kHeaderBytes = 84;  // 80-byte header and the uint32 triangle count
constexpr size_t kFacetBytes = 50;   // normal, three vertices (12 floats) and a uint16
constexpr uint64_t kMaxTriangles = INT32_MAX / 3;  // vertex ids are int, three per triangle

// Merges vertices by exact coordinates (open addressing on the bit pattern), numbering them in
// order of first appearance, so the result depends on nothing but the file.
class VertexMerger {
 public:
  explicit VertexMerger(size_t expected_refs) {
    size_t cap = 16;
    while (cap < 2 * expected_refs) cap *= 2;
    slots_.assign(cap, -1);
  }

  int id_of(double x, double y, double z, IndexedTriangles& out) {
    const double c[3] = {x + 0.0, y + 0.0, z + 0.0};  // -0 + 0 is +0: one key for both zeros
    const size_t mask = slots_.size() - 1;
    for (size_t s = hash(c) & mask;; s = (s + 1) & mask) {
      const int id = slots_[s];
      if (id < 0) return insert(s, c, out);
      if (std::memcmp(&out.vertices[3 * static_cast<size_t>(id)], c, sizeof c) == 0) return id;
    }
  }

 private:
  static size_t hash(const double c[3]) {
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int a = 0; a < 3; ++a) {
      uint64_t bits;
      std::memcpy(&bits, &c[a], sizeof bits);
      h = (h ^ bits) * 0xFF51AFD7ED558CCDull;
      h ^= h >> 32;
    }
    return static_cast<size_t>(h);
  }
  int insert(size_t slot, const double c[3], IndexedTriangles& out) {
    const int id = out.vertex_count();
    out.vertices.insert(out.vertices.end(), c, c + 3);
    slots_[slot] = id;
    if (2 * static_cast<size_t>(id + 1) > slots_.size()) grow(out);
    return id;
  }
  void grow(const IndexedTriangles& out) {
    std::vector<int> old(slots_.size() * 2, -1);
    old.swap(slots_);
    const size_t mask = slots_.size() - 1;
    for (int id : old) {
      if (id < 0) continue;
      size_t s = hash(&out.vertices[3 * static_cast<size_t>(id)]) & mask;
      while (slots_[s] >= 0) s = (s + 1) & mask;
      slots_[s] = id;
    }
  }
  std::vector<int> slots_;
};

// Adds one triangle from its nine coordinates; `where` names it in a message.
void add_triangle(const double v[9], VertexMerger& merger, IndexedTriangles& out,
                  const std::string& where) {
  for (int k = 0; k < 9; ++k)
    if (!std::isfinite(v[k]))
      throw InputError(where + ": vertex coordinate " + std::to_string(v[k]) + " is not finite");
  for (int k = 0; k < 3; ++k)
    out.triangles.push_back(merger.id_of(v[3 * k], v[3 * k + 1], v[3 * k + 2], out));
}

uint32_t binary_count(std::string_view bytes) {
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, sizeof n);
  return n;
}

bool is_binary(std::string_view bytes) {
  return bytes.size() >= kHeaderBytes &&
         bytes.size() == kHeaderBytes + kFacetBytes * static_cast<uint64_t>(binary_count(bytes));
}

IndexedTriangles parse_binary(std::string_view bytes, const std::string& origin) {
  const uint32_t n = binary_count(bytes);
  if (n == 0) throw InputError(origin + ": binary STL with no triangles");
  if (n > kMaxTriangles)
    throw InputError(origin + ": " + std::to_string(n) + " triangles, more than hexsmooth indexes");
  IndexedTriangles out;
  out.triangles.reserve(3 * static_cast<size_t>(n));  // n checked against the file size
  VertexMerger merger(3 * static_cast<size_t>(n) / 2);
  for (uint32_t t = 0; t < n; ++t) {
    const char* facet = bytes.data() + kHeaderBytes + kFacetBytes * static_cast<size_t>(t);
    float f[9];
    std::memcpy(f, facet + 12, sizeof f);  // after the normal
    double v[9];
    for (int k = 0; k < 9; ++k) v[k] = f[k];
    add_triangle(v, merger, out, origin + ": triangle " + std::to_string(t + 1));
  }
  return out;
}

// The ASCII form's tokens, with the line each is on.
class Tokens {
 public:
  Tokens(std::string_view text, const std::string& origin) : text_(text), origin_(origin) {}

  bool at_end() {
    skip_space();
    return pos_ == text_.size();
  }
  std::string_view next(const char* wanted) {
    skip_space();
    if (pos_ == text_.size()) fail(std::string("ends early (truncated?): expected ") + wanted);
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void expect(const char* keyword) {
    const std::string_view t = next(keyword);
    if (!same_word(t, keyword)) wrong(t, std::string("'") + keyword + "'");
  }
  double number(const char* what) {
    std::string_view t = next(what);
    std::string_view digits = t.size() > 1 && t[0] == '+' ? t.substr(1) : t;
    double v = 0.0;
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (r.ec != std::errc() || r.ptr != digits.data() + digits.size()) wrong(t, what);
    return v;
  }
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  std::string where() const { return origin_ + ":" + std::to_string(line_); }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where() + ": " + what); }

  static bool same_word(std::string_view t, const char* word) {
    const size_t n = std::strlen(word);
    if (t.size() != n) return false;
    for (size_t i = 0; i < n; ++i)
      if (std::tolower(static_cast<unsigned char>(t[i])) != word[i]) return false;
    return true;
  }

 private:
  // A wrong token; cut off by the end of the file, it is a truncated file.
  [[noreturn]] void wrong(std::string_view t, const std::string& wanted) const {
    if (pos_ == text_.size()) fail("ends early (truncated?): expected " + wanted);
    fail("expected " + wanted + ", found '" + shown(t) + "'");
  }
  void skip_space() {
    for (; pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])); ++pos_)
      if (text_[pos_] == '\n') ++line_;
  }
  // A token as a message may show it: at most 40 printable characters.
  static std::string shown(std::string_view t) {
    std::string s;
    for (size_t i = 0; i < t.size() && i < 40; ++i)
      s += std::isprint(static_cast<unsigned char>(t[i])) ? t[i] : '?';
    return t.size() > 40 ? s + "..." : s;
  }
  std::string_view text_;
  const std::string& origin_;
  size_t pos_ = 0;
  int64_t line_ = 1;
};

void parse_facet(Tokens& in, VertexMerger& merger, IndexedTriangles& out) {
  in.expect("normal");
  for (int k = 0; k < 3; ++k) in.number("a normal component");  // ignored, NaN included
  in.expect("outer");
  in.expect("loop");
  double v[9];
  for (int k = 0; k < 3; ++k) {
    in.expect("vertex");
    for (int a = 0; a < 3; ++a) {
      v[3 * k + a] = in.number("a vertex coordinate");
      if (!std::isfinite(v[3 * k + a]))
        in.fail("vertex coordinate " + std::to_string(v[3 * k + a]) + " is not finite");
    }
  }
  in.expect("endloop");
  in.expect("endfacet");
  if (out.triangle_count() >= static_cast<int>(kMaxTriangles))
    in.fail("more triangles than hexsmooth indexes");
  add_triangle(v, merger, out, in.where());
}

IndexedTriangles parse_ascii(std::string_view text, const std::string& origin) {
  Tokens in(text, origin);
  IndexedTriangles out;
  VertexMerger merger(text.size() / 200);  // a facet takes at least ~100 bytes of text
  while (!in.at_end()) {
    in.expect("solid");
    in.skip_line();  // the solid's name
    for (;;) {
      const std::string_view t = in.next("'facet' or 'endsolid'");
      if (Tokens::same_word(t, "endsolid")) break;
      if (!Tokens::same_word(t, "facet")) in.fail("expected 'facet' or 'endsolid'");
      parse_facet(in, merger, out);
    }
    in.skip_line();
  }
  if (out.triangles.empty()) throw InputError(origin + ": ASCII STL with no triangles");
  return out;
}

// ASCII: "solid" first, and no NUL byte early on (a binary file whose header says "solid" but
// whose size does not match its count has floats, and so zero bytes, soon after the header).
bool looks_ascii(std::string_view bytes) {
  if (bytes.substr(0, 512).find('\0') != std::string_view::npos) return false;
  size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return bytes.size() - i >= 5 && Tokens::same_word(bytes.substr(i, 5), "solid");
}

}  // namespace

IndexedTriangles parse_stl(const std::string& bytes, const std::string& origin) {
  if (is_binary(bytes) || looks_ascii(bytes)) {
    IndexedTriangles t =
        is_binary(bytes) ? parse_binary(bytes, origin) : parse_ascii(bytes, origin);
    t.origin = origin;
    return t;
  }
  if (bytes.size() < kHeaderBytes)
    throw InputError(origin + ": not an STL file (" + std::to_string(bytes.size()) +
                     " bytes: shorter than a binary header, and no 'solid' keyword)");
  throw InputError(origin + ": not an STL file, or a truncated one: its binary header counts " +
                   std::to_string(binary_count(bytes)) + " triangles (" +
                   std::to_string(kHeaderBytes + kFacetBytes * uint64_t{binary_count(bytes)}) +
                   " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
}

IndexedTriangles read_stl(const std::string& path) {
  return parse_stl(read_input_file(path), path);
}

}  // namespace hexsmooth
