// The legacy VTK reader's cursor over a file's text: tokens, integers and counts, typed value
// arrays (ASCII or big-endian BINARY), each bounded by what is left of the file, and the one-line
// "PATH:LINE: what" errors; the data types VTK's legacy format names. Used by
// vtk_legacy_reader.cpp alone.
#pragma once

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "util/checked.hpp"
#include "util/errors.hpp"

namespace hexsmooth::vtk_legacy {

constexpr int kVtkHexahedron = 12;
constexpr int64_t kMaxCount = INT32_MAX;  // HexMesh indexes nodes and hexes with int32_t
constexpr double kExactIntegers = 9007199254740992.0;  // 2^53: doubles hold every integer below
constexpr size_t kEchoChars = 40;  // longest piece of a token shown in a message

// Text from the file as it may appear in a one-line message: control and non-ASCII bytes as \xNN
// (a binary token cannot break the line), at most `limit` characters of it.
inline std::string printable(std::string_view t, size_t limit) {
  std::string s;
  for (size_t i = 0; i < t.size() && i < limit; ++i) {
    const unsigned char c = static_cast<unsigned char>(t[i]);
    if (c >= 0x20 && c < 0x7f) {
      s += static_cast<char>(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      s += hex;
    }
  }
  if (t.size() > limit) s += "...";
  return s;
}
inline std::string quoted(std::string_view token) {
  return "'" + printable(token, kEchoChars) + "'";
}

// A value as a message shows it: 12, 9000000000000000000, 1.5, nan, -inf.
inline std::string number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9223372036854775808.0)
    return std::to_string(static_cast<int64_t>(v));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline bool is_integer(double v) { return std::isfinite(v) && v == std::floor(v); }

// A legacy VTK data type: bytes per value in BINARY files, and which values it holds.
struct DataType {
  const char* name;
  int size;
  bool is_float, is_signed;

  // Whether v is a value of this type (any number for the float types).
  bool holds(double v) const {
    if (is_float) return true;
    const double top = std::ldexp(1.0, 8 * size - (is_signed ? 1 : 0));  // exact power of two
    return is_integer(v) && v >= (is_signed ? -top : 0.0) && v < top;
  }
  std::string a_name() const {
    return (std::strchr("aeiou", name[0]) ? "an " : "a ") + std::string(name);
  }
};

// The names VTK's own reader accepts ("long" as on LP64; vtkIdType as the 32-bit int that the
// legacy writer writes), plus vtktypeint32/uint32.
// clang-format off
inline constexpr DataType kTypes[] = {
    {"float", 4, true, true},           {"double", 8, true, true},
    {"int", 4, false, true},            {"unsigned_int", 4, false, false},
    {"char", 1, false, true},           {"signed_char", 1, false, true},
    {"unsigned_char", 1, false, false}, {"short", 2, false, true},
    {"unsigned_short", 2, false, false}, {"long", 8, false, true},
    {"unsigned_long", 8, false, false}, {"vtkIdType", 4, false, true},
    {"vtktypeint32", 4, false, true},   {"vtktypeuint32", 4, false, false},
    {"vtktypeint64", 8, false, true},   {"vtktypeuint64", 8, false, false}};
// clang-format on
inline const DataType& kFloat = kTypes[0];
inline const DataType& kInt = kTypes[2];
inline const DataType& kUnsignedChar = kTypes[6];

// The type a file token names, ignoring case as VTK does; nullptr for any other name.
inline const DataType* find_type(std::string_view name) {
  for (const DataType& t : kTypes)
    if (name.size() == std::strlen(t.name) &&
        std::equal(name.begin(), name.end(), t.name, [](char a, char b) {
          return std::tolower(uint8_t(a)) == std::tolower(uint8_t(b));
        }))
      return &t;
  return nullptr;
}

// No extra requirement on an array's values beyond its type.
struct AnyValue {
  std::string operator()(double, uint64_t) const { return {}; }
};

class Cursor {
 public:
  Cursor(const std::string& path, std::string text)
      : path_(printable(path, std::string::npos)), text_(std::move(text)) {}

  [[noreturn]] void fail(const std::string& msg) const { fail_at(line_, msg); }
  [[noreturn]] void fail_at(int64_t line, const std::string& msg) const {
    throw InputError(path_ + ":" + std::to_string(line) + ": " + msg);
  }
  int64_t line() const { return line_; }
  // At the end of the file: the line of its last byte, where "unexpected end of file" is.
  [[noreturn]] void fail_at_end(const std::string& msg) const {
    fail_at(line_ - (!text_.empty() && text_.back() == '\n' ? 1 : 0), msg);
  }
  void set_binary(bool binary) { binary_ = binary; }
  bool binary() const { return binary_; }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::string_view token(const char* what) {
    skip_space();
    if (pos_ >= text_.size()) fail_at_end(std::string("unexpected end of file, expected ") + what);
    const size_t begin = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return std::string_view(text_).substr(begin, pos_ - begin);
  }
  std::string_view peek_token() {
    const size_t pos = pos_;
    const int64_t line = line_;
    skip_space();
    size_t end = pos_;
    while (end < text_.size() && !is_space(text_[end])) ++end;
    std::string_view t = std::string_view(text_).substr(pos_, end - pos_);
    pos_ = pos;
    line_ = line;
    return t;
  }
  // The next token if it is on the current line, else "" (a header's optional last field: its data
  // starts on the next line, and in BINARY files that data is not text).
  std::string_view peek_on_this_line() {
    size_t begin = pos_;
    while (begin < text_.size() && (text_[begin] == ' ' || text_[begin] == '\t')) ++begin;
    size_t end = begin;
    while (end < text_.size() && !is_space(text_[end])) ++end;
    return std::string_view(text_).substr(begin, end - begin);
  }
  // The rest of the current line, without its line break; "" at the end of the file.
  std::string line_text() {
    const size_t end = text_.find('\n', pos_);
    std::string s = text_.substr(pos_, end == std::string::npos ? std::string::npos : end - pos_);
    if (end != std::string::npos) ++line_;
    pos_ = end == std::string::npos ? text_.size() : end + 1;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  }
  bool at_end_of_text() const { return pos_ >= text_.size(); }
  int64_t integer(const char* what) {
    std::string_view t = token(what);
    int64_t v = 0;
    auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size())
      fail(std::string("expected ") + what + ", found " + quoted(t));
    return v;
  }
  // A count or size: an integer, not negative.
  int64_t count(const char* what) {
    const int64_t v = integer(what);
    if (v < 0) fail(std::string(what) + " must not be negative, found " + std::to_string(v));
    return v;
  }
  // A data type name for the array `what`.
  const DataType& data_type(const std::string& what) {
    const std::string_view t = token(("the " + what + " data type").c_str());
    const DataType* type = find_type(t);
    if (!type)
      fail("unknown data type " + quoted(t) + " for " + what +
           " (expected float, double, int, long, unsigned_char, vtktypeint64, ...)");
    return *type;
  }

  // Reads `count` values of `type` as doubles (exact for integers below 2^53). Each must be a value
  // of its type; check(value, index) says what else is wrong with it ("" when nothing), with the
  // cursor on the value's line. Allocates for no more values than the rest of the file can hold.
  template <class Check = AnyValue>
  std::vector<double> values(uint64_t count, const DataType& type, const std::string& what,
                             Check&& check = {}) {
    return binary_ ? binary_values(count, type, what, check)
                   : ascii_values(count, type, what, check);
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  uint64_t bytes_left() const { return text_.size() - pos_; }
  std::string value_place(const std::string& what, uint64_t i, uint64_t count) const {
    return what + " (value " + std::to_string(i + 1) + " of " + std::to_string(count) + ")";
  }

  template <class Check>
  std::vector<double> ascii_values(uint64_t count, const DataType& type, const std::string& what,
                                   Check& check) {
    std::vector<double> out;
    // Each value takes a byte and a separator: a count beyond (bytes left + 1) / 2 cannot be
    // there, and reading stops at the end of the file, naming where, without having allocated it.
    out.reserve(std::min<uint64_t>(count, (bytes_left() + 1) / 2));
    for (uint64_t i = 0; i < count; ++i) {
      skip_space();
      if (pos_ >= text_.size())
        fail_at_end("unexpected end of file in " + what + " (read " + std::to_string(i) + " of " +
                    std::to_string(count) + " values)");
      const size_t begin = pos_;
      while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
      const std::string_view t = std::string_view(text_).substr(begin, pos_ - begin);
      double v = 0;
      auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (ec != std::errc() || end != t.data() + t.size())
        fail("expected a number in " + value_place(what, i, count) + ", found " + quoted(t));
      if (!type.holds(v))
        fail("expected " + type.a_name() + " in " + value_place(what, i, count) + ", found " +
             quoted(t));
      const std::string problem = check(v, i);
      if (!problem.empty()) fail(problem);
      out.push_back(v);
    }
    return out;
  }

  template <class Check>
  std::vector<double> binary_values(uint64_t count, const DataType& type, const std::string& what,
                                    Check& check) {
    // Binary data starts right after the newline that ends the header line.
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) ++pos_, ++line_;
    uint64_t bytes = 0;
    const bool fits = checked_mul<uint64_t>(count, type.size, &bytes);
    if (!fits || bytes > bytes_left())
      fail("unexpected end of file in binary " + what + " (need " +
           (fits ? std::to_string(bytes) : "more than 2^64") + " bytes, " +
           std::to_string(bytes_left()) + " left)");
    std::vector<double> out(count);  // count <= bytes left
    const unsigned char* p = reinterpret_cast<const unsigned char*>(text_.data()) + pos_;
    for (uint64_t i = 0; i < count; ++i, p += type.size) {
      uint64_t bits = 0;
      for (int b = 0; b < type.size; ++b) bits = (bits << 8) | p[b];  // big-endian
      out[i] = decode(bits, type);
      const std::string problem = check(out[i], i);
      if (!problem.empty()) fail(problem);
      line_ += std::count(p, p + type.size, '\n');
    }
    pos_ += bytes;
    return out;
  }
  static double decode(uint64_t bits, const DataType& type) {
    if (type.is_float && type.size == 8) {
      double d;
      std::memcpy(&d, &bits, 8);
      return d;
    }
    if (type.is_float) {
      const uint32_t b32 = static_cast<uint32_t>(bits);
      float f;
      std::memcpy(&f, &b32, 4);
      return f;
    }
    if (!type.is_signed) return static_cast<double>(bits);
    const int shift = 64 - 8 * type.size;  // sign-extend
    return static_cast<double>(static_cast<int64_t>(bits << shift) >> shift);
  }

  std::string path_;  // printable, for messages
  std::string text_;
  size_t pos_ = 0;
  int64_t line_ = 1;
  bool binary_ = false;
};

}  // namespace hexsmooth::vtk_legacy
