#include "io/npy_reader.hpp"

#include <cctype>
#include <cstring>
#include <string_view>

#include "util/checked.hpp"
#include "util/errors.hpp"
#include "util/input_file.hpp"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "'<' data is copied as it is in memory");

namespace hexsmooth {
namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicBytes = 6;
constexpr uint64_t kMaxVoxels = INT32_MAX;  // voxel ids are int
constexpr uint64_t kMaxLabel = INT32_MAX;   // labels are int32
constexpr int kMaxNesting = 16;  // tuples and lists in a structured descr; deeper: refused
constexpr uint64_t kMaxHeaderBytes = 10000;  // numpy.load's own default limit (max_header_size)

// A value as numpy's header writes them: a string, an integer, True/False, a tuple or a list.
struct Literal {
  enum Kind { kString, kInteger, kBool, kTuple, kList } kind = kString;
  std::string text;        // a string's content (escapes as written), an integer's digits
  uint64_t magnitude = 0;  // an integer's absolute value (when it fits)
  bool negative = false;
  bool fits = true;  // the integer fits in 64 bits
  bool truth = false;
  std::vector<Literal> items;
};

// At most 40 printable characters of a value, for a message.
std::string shown(std::string_view t) {
  std::string s;
  for (size_t i = 0; i < t.size() && i < 40; ++i)
    s += std::isprint(static_cast<unsigned char>(t[i])) ? t[i] : '?';
  return t.size() > 40 ? s + "..." : s;
}

// The header dict: a recursive-descent parser of the Python literal syntax numpy writes.
class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& origin) : text_(text), origin_(origin) {}

  std::vector<std::pair<std::string, Literal>> dict() {
    std::vector<std::pair<std::string, Literal>> entries;
    expect('{', "'{' (the header is a Python dict)");
    for (;;) {
      skip_space();
      if (peek() == '}') break;
      const size_t at = pos_;
      if (peek() != '\'' && peek() != '"') fail("a quoted key or '}'");
      const std::string key = value(0).text;
      for (const auto& [k, v] : entries)
        if (k == key) fail_at(at, "key '" + shown(key) + "' appears twice");
      expect(':', "':' after the key '" + shown(key) + "'");
      entries.emplace_back(key, value(0));
      skip_space();
      if (peek() == '}') break;
      expect(',', "',' or '}'");
    }
    ++pos_;
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n')) ++pos_;
    if (pos_ != text_.size()) fail("only spaces and a newline after the dict");
    return entries;
  }

  [[noreturn]] void fail_at(size_t at, const std::string& what) const {
    throw InputError(origin_ + ": malformed .npy header at column " + std::to_string(at + 1) +
                     ": " + what);
  }

 private:
  Literal value(int depth) {
    skip_space();
    if (depth > kMaxNesting) fail_at(pos_, "nested deeper than " + std::to_string(kMaxNesting));
    const char c = peek();
    if (c == '\'' || c == '"') return string_literal();
    if (c == '(' || c == '[') return sequence(depth);
    if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) return integer();
    for (const char* word : {"True", "False"})
      if (text_.substr(pos_, std::strlen(word)) == word) {
        pos_ += std::strlen(word);
        Literal l;
        l.kind = Literal::kBool;
        l.truth = word[0] == 'T';
        return l;
      }
    fail("a string, an integer, True, False, a tuple or a list");
  }

  Literal string_literal() {
    const size_t start = pos_;
    const char quote = text_[pos_++];
    Literal l;
    for (;;) {
      if (pos_ >= text_.size() || text_[pos_] == '\n')
        fail_at(start, "a string with no closing quote");
      const char c = text_[pos_++];
      if (c == quote) break;
      l.text += c;
      if (c == '\\' && pos_ < text_.size() && text_[pos_] != '\n') l.text += text_[pos_++];
    }
    return l;
  }

  // A decimal integer; Python 2's numpy wrote shapes as longs ("3L").
  Literal integer() {
    Literal l;
    l.kind = Literal::kInteger;
    const size_t start = pos_;
    if (peek() == '-') {
      l.negative = true;
      ++pos_;
    }
    if (!std::isdigit(static_cast<unsigned char>(peek()))) fail("a digit");
    while (std::isdigit(static_cast<unsigned char>(peek()))) {
      const uint64_t d = static_cast<uint64_t>(text_[pos_++] - '0');
      l.fits = l.fits && checked_mul<uint64_t>(l.magnitude, 10, &l.magnitude) &&
               checked_add<uint64_t>(l.magnitude, d, &l.magnitude);
    }
    l.text = std::string(text_.substr(start, pos_ - start));
    if (peek() == 'L') ++pos_;
    if (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '.' || peek() == '_')
      fail("a decimal integer (" + shown(l.text) + " followed by more)");
    return l;
  }

  // (a, b), (a,), (), [a, b], [] ; a trailing comma allowed.
  Literal sequence(int depth) {
    const char close = text_[pos_] == '(' ? ')' : ']';
    Literal l;
    l.kind = close == ')' ? Literal::kTuple : Literal::kList;
    ++pos_;
    bool comma = false;  // a one-item tuple needs its comma: (3) is the integer 3
    for (;;) {
      skip_space();
      if (peek() == close) break;
      l.items.push_back(value(depth + 1));
      skip_space();
      if (peek() == close) break;
      expect(',', std::string("',' or '") + close + "'");
      comma = true;
    }
    ++pos_;
    if (close == ')' && l.items.size() == 1 && !comma) return l.items[0];
    return l;
  }

  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void skip_space() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n'))
      ++pos_;
  }
  void expect(char c, const std::string& what) {
    skip_space();
    if (peek() != c) fail(what);
    ++pos_;
  }
  [[noreturn]] void fail(const std::string& wanted) const {
    if (pos_ >= text_.size()) fail_at(pos_, "ends early: expected " + wanted);
    std::string_view found = text_.substr(pos_, 12);
    while (!found.empty() && std::isspace(static_cast<unsigned char>(found.back())))
      found.remove_suffix(1);
    fail_at(pos_, "expected " + wanted + ", found '" + shown(found) + "'");
  }

  std::string_view text_;
  const std::string& origin_;
  size_t pos_ = 0;
};

struct Dtype {
  bool is_signed = false;
  int bytes = 0;
  bool swap = false;  // big-endian in the file
};

Dtype dtype_of(const Literal& descr, const std::string& origin) {
  if (descr.kind == Literal::kList)
    throw InputError(origin +
                     ": unsupported dtype: a structured array (descr lists fields); "
                     "labels must be one integer per voxel");
  if (descr.kind != Literal::kString)
    throw InputError(origin + ": malformed .npy header: 'descr' is not a string");
  const std::string& d = descr.text;
  const std::string unsupported = origin + ": unsupported dtype '" + shown(d) + "'";
  Dtype t;
  if (d.size() != 3 || (d[1] != 'u' && d[1] != 'i') || std::strchr("1248", d[2]) == nullptr ||
      d[2] == '\0')
    throw InputError(unsupported + " (labels must be integers: u1, i1, u2, i2, u4, i4, u8, i8)");
  t.is_signed = d[1] == 'i';
  t.bytes = d[2] - '0';
  if (d[0] == '>')
    t.swap = t.bytes > 1;
  else if (d[0] != '<' && !(d[0] == '|' && t.bytes == 1))
    throw InputError(unsupported + " (byte order must be '<' or '>'" +
                     (t.bytes == 1 ? ", or '|'" : "") + ")");
  return t;
}

std::string shape_text(const std::vector<Literal>& extents) {
  std::string s = "(";
  for (size_t a = 0; a < extents.size(); ++a) s += (a ? ", " : "") + shown(extents[a].text);
  return s + (extents.size() == 1 ? ",)" : ")");
}

// One file element as a 64-bit value: its bits, byte-swapped when the file is big-endian.
template <int kBytes>
uint64_t element_bits(const char* p, bool swap) {
  uint64_t v = 0;
  unsigned char b[kBytes];
  std::memcpy(b, p, kBytes);
  for (int i = 0; i < kBytes; ++i) v |= uint64_t{b[swap ? kBytes - 1 - i : i]} << (8 * i);
  return v;
}

template <int kBytes>
void convert(const char* data, const Dtype& t, bool fortran, LabelVolume& v) {
  const int64_t nx = v.nx, ny = v.ny, nz = v.nz;
  int64_t e = 0;  // element index in the file
  for (int64_t outer = 0; outer < (fortran ? nz : nx); ++outer)
    for (int64_t mid = 0; mid < ny; ++mid)
      for (int64_t inner = 0; inner < (fortran ? nx : nz); ++inner, ++e) {
        const uint64_t bits = element_bits<kBytes>(data + kBytes * e, t.swap);
        const int64_t i = fortran ? inner : outer, k = fortran ? outer : inner;
        const bool negative = t.is_signed && (bits >> (8 * kBytes - 1)) != 0;
        if (negative || bits > kMaxLabel) {
          constexpr int kShift = 64 - 8 * kBytes;  // sign-extends the element to 64 bits
          const int64_t value = static_cast<int64_t>(bits << kShift) >> kShift;
          throw InputError(
              v.origin + ": label " + (negative ? std::to_string(value) : std::to_string(bits)) +
              " at voxel (" + std::to_string(i) + ", " + std::to_string(mid) + ", " +
              std::to_string(k) + ") is " + (negative ? "negative" : "above 2147483647"));
        }
        v.labels[static_cast<size_t>(i + nx * (mid + ny * k))] = static_cast<int32_t>(bits);
      }
}

// The header text after magic, version and length, each checked against the file.
std::string_view header_of(const std::string& bytes, const std::string& origin) {
  if (bytes.compare(0, 4, "PK\x03\x04") == 0)
    throw InputError(origin +
                     ": not an .npy file but a zip archive (an .npz? numpy.save writes "
                     "one array as .npy)");
  if (bytes.size() < kMagicBytes || bytes.compare(0, kMagicBytes, kMagic, kMagicBytes) != 0)
    throw InputError(origin + ": not an .npy file (it does not start with \\x93NUMPY)");
  if (bytes.size() < kMagicBytes + 2)
    throw InputError(origin + ": truncated .npy file: it ends inside the version");
  const int major = static_cast<unsigned char>(bytes[6]);
  const int minor = static_cast<unsigned char>(bytes[7]);
  if (major < 1 || major > 3 || minor != 0)
    throw InputError(origin + ": .npy format version " + std::to_string(major) + "." +
                     std::to_string(minor) + " is not supported (1.0, 2.0 or 3.0)");
  const size_t length_bytes = major == 1 ? 2 : 4;  // uint16 in 1.0, uint32 after
  const size_t prefix = kMagicBytes + 2 + length_bytes;
  if (bytes.size() < prefix)
    throw InputError(origin + ": truncated .npy file: it ends inside the header length");
  uint64_t header_bytes = 0;
  for (size_t b = 0; b < length_bytes; ++b)
    header_bytes |= uint64_t{static_cast<unsigned char>(bytes[8 + b])} << (8 * b);
  if (header_bytes > bytes.size() - prefix)
    throw InputError(origin + ": truncated .npy file: its header length " +
                     std::to_string(header_bytes) + " runs past the end of the file (" +
                     std::to_string(bytes.size()) + " bytes)");
  if (header_bytes > kMaxHeaderBytes)
    throw InputError(origin + ": .npy header of " + std::to_string(header_bytes) +
                     " bytes, longer than the 10000 numpy.load reads by default");
  return std::string_view(bytes.data() + prefix, static_cast<size_t>(header_bytes));
}

struct Header {
  std::string descr;
  Dtype type;
  bool fortran = false;
  std::vector<Literal> extents;  // integers that fit in 64 bits, none negative
};

// The header dict's three keys, each of the kind numpy writes.
Header fields_of(std::string_view text, const std::string& origin) {
  const auto entries = HeaderParser(text, origin).dict();
  const Literal* descr = nullptr;
  const Literal* fortran = nullptr;
  const Literal* shape = nullptr;
  for (const auto& [key, v] : entries) {
    if (key == "descr")
      descr = &v;
    else if (key == "fortran_order")
      fortran = &v;
    else if (key == "shape")
      shape = &v;
    else
      throw InputError(origin + ": malformed .npy header: unknown key '" + shown(key) +
                       "' (expected descr, fortran_order, shape)");
  }
  const std::pair<const char*, const Literal*> wanted[] = {
      {"descr", descr}, {"fortran_order", fortran}, {"shape", shape}};
  for (const auto& [name, v] : wanted)
    if (v == nullptr) throw InputError(origin + ": malformed .npy header: no '" + name + "' key");
  if (fortran->kind != Literal::kBool)
    throw InputError(origin + ": malformed .npy header: 'fortran_order' is not True or False");
  if (shape->kind != Literal::kTuple)
    throw InputError(origin + ": malformed .npy header: 'shape' is not a tuple");
  for (const Literal& extent : shape->items) {
    if (extent.kind != Literal::kInteger)
      throw InputError(origin + ": malformed .npy header: 'shape' holds something not an integer");
    if (extent.negative)
      throw InputError(origin + ": shape " + shape_text(shape->items) + " has a negative extent");
    if (!extent.fits)
      throw InputError(origin + ": shape " + shape_text(shape->items) + " has an extent " +
                       shown(extent.text) + " that does not fit in 64 bits");
  }
  Header h;
  h.type = dtype_of(*descr, origin);
  h.descr = descr->text;
  h.fortran = fortran->truth;
  h.extents = shape->items;
  return h;
}

}  // namespace

LabelVolume parse_npy_labels(const std::string& bytes, const std::string& origin) {
  const std::string_view text = header_of(bytes, origin);
  const Header h = fields_of(text, origin);
  const std::string dims = shape_text(h.extents);
  if (h.extents.size() != 3)
    throw InputError(origin + ": shape " + dims + " is not 3-D (labels are an array [x][y][z])");
  uint64_t voxels = 1;
  for (const Literal& extent : h.extents) {
    if (extent.magnitude == 0)
      throw InputError(origin + ": shape " + dims + " has an extent 0 (each must be at least 1)");
    if (!checked_mul<uint64_t>(voxels, extent.magnitude, &voxels))
      throw InputError(origin + ": shape " + dims + ": the voxel count overflows 64 bits");
  }
  if (voxels > kMaxVoxels)
    throw InputError(origin + ": shape " + dims + " has " + std::to_string(voxels) +
                     " voxels, more than 2147483647");
  const uint64_t data_bytes = voxels * static_cast<uint64_t>(h.type.bytes);  // at most 2^34
  const char* data = text.data() + text.size();
  const uint64_t file_data = static_cast<uint64_t>(bytes.data() + bytes.size() - data);
  if (data_bytes != file_data)
    throw InputError(origin + ": shape " + dims + " of '" + shown(h.descr) + "' needs " +
                     std::to_string(data_bytes) + " data bytes, the file has " +
                     std::to_string(file_data) + " after its header (" +
                     (file_data < data_bytes ? "truncated" : "trailing bytes") + ")");

  LabelVolume v;
  v.origin = origin;
  v.nx = static_cast<int>(h.extents[0].magnitude);
  v.ny = static_cast<int>(h.extents[1].magnitude);
  v.nz = static_cast<int>(h.extents[2].magnitude);
  v.labels.resize(static_cast<size_t>(voxels));  // the file holds voxels * item size bytes
  switch (h.type.bytes) {
    case 1:
      convert<1>(data, h.type, h.fortran, v);
      break;
    case 2:
      convert<2>(data, h.type, h.fortran, v);
      break;
    case 4:
      convert<4>(data, h.type, h.fortran, v);
      break;
    default:
      convert<8>(data, h.type, h.fortran, v);
      break;
  }
  return v;
}

LabelVolume read_npy_labels(const std::string& path) {
  return parse_npy_labels(read_input_file(path), path);
}

}  // namespace hexsmooth
