// SPDX-License-Identifier: LGPL-3.0-or-later
// Machine-word (128-bit) arithmetic for the common cases of the exact
// paths: decimal input and outputs whose integers fit two limbs. GCC and
// Clang's __int128; GMP's limbs of 64 bits.
#ifndef PONYX_INTERNAL_WORDS_HPP
#define PONYX_INTERNAL_WORDS_HPP

#include <ponyx/export.hpp>

#include <ponyx/number.hpp>

#include <cstdint>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal::words {

__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;
static_assert(GMP_NUMB_BITS == 64, "the 128-bit conversions assume 64-bit limbs");

/// z = ±u, into z's own limbs (one word needs no reallocation: mpz_init
/// allocates one).
inline void set_integer(mpz_ptr z, u128 u, bool negative) {
  const auto high = static_cast<mp_limb_t>(u >> 64);
  const mp_size_t size = high != 0 ? 2 : u != 0 ? 1 : 0;
  mp_limb_t* limbs = mpz_limbs_write(z, size > 0 ? size : 1);
  limbs[0] = static_cast<mp_limb_t>(u);
  if (size == 2) limbs[1] = high;
  mpz_limbs_finish(z, negative ? -size : size);
}
inline u128 magnitude(i128 x) { return x < 0 ? -static_cast<u128>(x) : static_cast<u128>(x); }
/// z = x, into z's own limbs.
inline void set_integer(mpz_ptr z, i128 x) { set_integer(z, magnitude(x), x < 0); }

/// u mod 5 from its words (2^64 = 1 mod 5): no 128-bit division.
inline bool divisible_by_5(u128 u) {
  return (static_cast<std::uint64_t>(u) % 5 + static_cast<std::uint64_t>(u >> 64) % 5) % 5 == 0;
}
/// 5^-1 mod 2^128: u / 5 = u · inverse_of_5 when 5 divides u.
constexpr u128 inverse_of_5 =
    (static_cast<u128>(0xCCCCCCCCCCCCCCCCULL) << 64) | 0xCCCCCCCCCCCCCCCDULL;
static_assert(static_cast<u128>(5) * inverse_of_5 == 1, "5 · 5^-1 = 1 mod 2^128");

/// out = num / (2^twos 5^fives), canonical, into out's own limbs: the
/// factors 2 and 5 that num shares with the denominator cancelled directly
/// (no gcd: they are its only primes). Defined in number.cpp.
void set_quotient_2_5(Rational& out, i128 num, unsigned long twos, unsigned long fives);
/// r = N · 10^-sh, canonical (decimal_rational in machine integers), into
/// r's own limbs. Defined in number.cpp.
void set_decimal(Rational& r, i128 N, long sh);

}  // namespace ponyx::internal::words

PONYX_END_EXPORTS
#endif
