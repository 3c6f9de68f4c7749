// host/util: overflow-checked 64-bit integer arithmetic for counts and sizes that come from
// files or options, where `3 * n` or `offset + count` must never wrap (signed overflow is
// undefined behaviour; unsigned wrap-around makes a huge request look small).
//
// Each function stores the exact result in *out and returns true, or returns false when the exact
// result does not fit in T (then *out holds the wrapped value: do not use it). Both operands and
// the result have the same type, int64_t or uint64_t, so no silent conversion sneaks in:
//
//   uint64_t bytes;
//   if (!checked_mul<uint64_t>(count, 8, &bytes) || bytes > left) throw InputError(...);
#pragma once

#include <cstdint>
#include <type_traits>

namespace hexsmooth {

template <class T>
constexpr bool kCheckedInteger = std::is_same_v<T, int64_t> || std::is_same_v<T, uint64_t>;

// *out = a * b; false on overflow.
template <class T>
[[nodiscard]] inline bool checked_mul(T a, T b, T* out) {
  static_assert(kCheckedInteger<T>, "checked_mul is for int64_t and uint64_t");
  return !__builtin_mul_overflow(a, b, out);
}

// *out = a + b; false on overflow.
template <class T>
[[nodiscard]] inline bool checked_add(T a, T b, T* out) {
  static_assert(kCheckedInteger<T>, "checked_add is for int64_t and uint64_t");
  return !__builtin_add_overflow(a, b, out);
}

}  // namespace hexsmooth
