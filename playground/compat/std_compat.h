// Included before every C++ file of the `wasm` preset: what the libc++ of Debian's Emscripten
// (3.1.6) lacks of the C++20 library the code uses.  std::bit_cast arrived in a later libc++;
// this is its definition (a memcpy of an object's representation, which the compiler folds).
#pragma once
#ifdef __cplusplus
#include <version>
#if !defined(__cpp_lib_bit_cast)
#include <cstring>
#include <type_traits>
namespace std {
template <class To, class From>
  requires(sizeof(To) == sizeof(From) && is_trivially_copyable_v<To> && is_trivially_copyable_v<From>)
constexpr To bit_cast(const From& from) noexcept {
  return __builtin_bit_cast(To, from);
}
}  // namespace std
#endif
#endif
