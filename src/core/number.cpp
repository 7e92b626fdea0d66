// SPDX-License-Identifier: LGPL-3.0-or-later
#include <ponyx/number.hpp>

#include "core/interval.hpp"
#include "core/words.hpp"

#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace ponyx {

namespace {
bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// 5^k and 10^k: for small k computed once per thread (the decimal
// conversions of every certified output need them), otherwise into
// `scratch` (distinct scratches for powers used together).
const Integer& power(unsigned long base, unsigned long k, Integer& scratch) {
  constexpr unsigned long cached = 160;
  thread_local std::vector<Integer> fives, tens;
  std::vector<Integer>& table = base == 5 ? fives : tens;
  if (table.empty()) {
    table.resize(cached);
    table[0] = 1;
    for (unsigned long i = 1; i < cached; ++i) table[i] = table[i - 1] * base;
  }
  if (k < cached) return table[k];
  mpz_ui_pow_ui(scratch.get_mpz_t(), base, k);
  return scratch;
}

Integer pow10(unsigned long e) {
  Integer scratch;
  return power(10, e, scratch);
}

// The exponent b with d = 5^b, or -1 when d (> 0, odd) is no power of 5.
// 5^b has floor(b log2 5) + 1 bits, so only two b fit d's size.
long power_of_five(const Integer& d) {
  if (d == 1) return 0;
  const double bits = static_cast<double>(mpz_sizeinbase(d.get_mpz_t(), 2));
  const long guess = static_cast<long>((bits - 1) / 2.321928094887362);
  for (long b = std::max(0L, guess - 1); b <= guess + 1; ++b)
    if (Integer p; power(5, static_cast<unsigned long>(b), p) == d) return b;
  return -1;
}

// Integer text with an optional sign.
bool parse_integer(std::string_view s, Integer& out) {
  bool neg = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    neg = s[0] == '-';
    s.remove_prefix(1);
  }
  if (!all_digits(s)) return false;
  out.set_str(std::string(s), 10);
  if (neg) out = -out;
  return true;
}
}  // namespace

bool parse_rational(std::string_view text, Rational& out, std::string& why,
                    const Number_limits& limits) {
  const long max_exponent = limits.max_exponent;
  if (text.empty()) {
    why = "empty number";
    return false;
  }
  if (text.size() > limits.max_chars) {
    why = "number literal longer than " + std::to_string(limits.max_chars) + " characters";
    return false;
  }
  if (auto slash = text.find('/'); slash != std::string_view::npos) {
    Integer p, q;
    if (!parse_integer(text.substr(0, slash), p) ||
        !all_digits(text.substr(slash + 1))) {
      why = "'" + std::string(text) + "' is not a fraction p/q of integers";
      return false;
    }
    q.set_str(std::string(text.substr(slash + 1)), 10);
    if (q == 0) {
      why = "zero denominator in '" + std::string(text) + "'";
      return false;
    }
    out = Rational(p, q);
    out.canonicalize();
    return true;
  }
  // Decimal: [+-] int [. frac] [(e|E) [+-] exp]
  std::string_view s = text;
  bool neg = false;
  if (s[0] == '-' || s[0] == '+') {
    neg = s[0] == '-';
    s.remove_prefix(1);
  }
  std::size_t i = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  std::string_view int_part = s.substr(0, i), frac_part;
  if (i < s.size() && s[i] == '.') {
    std::size_t j = i + 1;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
    frac_part = s.substr(i + 1, j - i - 1);
    if (frac_part.empty()) {
      why = "'" + std::string(text) + "': no digits after the decimal point";
      return false;
    }
    i = j;
  }
  if (int_part.empty()) {
    why = "'" + std::string(text) + "' is not a number";
    return false;
  }
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::string_view e = s.substr(i + 1);
    bool eneg = false;
    if (!e.empty() && (e[0] == '-' || e[0] == '+')) {
      eneg = e[0] == '-';
      e.remove_prefix(1);
    }
    if (!all_digits(e)) {
      why = "'" + std::string(text) + "': malformed exponent";
      return false;
    }
    std::size_t k = 0;
    while (k + 1 < e.size() && e[k] == '0') ++k;
    e.remove_prefix(k);
    if (e.size() > 9 || std::stol(std::string(e)) > max_exponent) {
      why = "'" + std::string(text) + "': exponent beyond +-" + std::to_string(max_exponent);
      return false;
    }
    exponent = std::stol(std::string(e));
    if (eneg) exponent = -exponent;
    i = s.size();
  }
  if (i != s.size()) {
    why = "'" + std::string(text) + "' is not a number";
    return false;
  }
  exponent -= static_cast<long>(frac_part.size());
  std::uint64_t small = 0;  // the digits, when they fit 19 decimal places
  if (int_part.size() + frac_part.size() <= 19) {
    for (char c : int_part) small = small * 10 + static_cast<std::uint64_t>(c - '0');
    for (char c : frac_part) small = small * 10 + static_cast<std::uint64_t>(c - '0');
    internal::words::set_decimal(out, static_cast<internal::words::i128>(small), -exponent);
  } else {
    Integer mant;
    mant.set_str(std::string(int_part) + std::string(frac_part), 10);
    out = decimal_rational(mant, exponent);
  }
  if (neg) out = -out;
  return true;
}

Rational decimal_rational(Integer n, long exp10) {
  if (n == 0) return Rational(0);
  Rational r;
  if (exp10 >= 0) {
    Integer p;
    n *= power(10, static_cast<unsigned long>(exp10), p);
    mpq_set_z(r.get_mpq_t(), n.get_mpz_t());
    return r;
  }
  // n / 10^k with k = -exp10: cancel the factors 2 and 5 that n shares with
  // 10^k (no gcd needed: they are the only primes of the denominator).
  const unsigned long k = static_cast<unsigned long>(-exp10);
  const unsigned long twos = std::min<unsigned long>(mpz_scan1(n.get_mpz_t(), 0), k);
  mpz_tdiv_q_2exp(n.get_mpz_t(), n.get_mpz_t(), twos);
  unsigned long fives = 0;
  while (fives < k && mpz_divisible_ui_p(n.get_mpz_t(), 5)) {
    mpz_divexact_ui(n.get_mpz_t(), n.get_mpz_t(), 5);
    ++fives;
  }
  Integer d, p;
  mpz_mul_2exp(d.get_mpz_t(), power(5, k - fives, p).get_mpz_t(), k - twos);
  mpz_swap(mpq_numref(r.get_mpq_t()), n.get_mpz_t());
  mpz_swap(mpq_denref(r.get_mpq_t()), d.get_mpz_t());
  return r;  // canonical: n and d are coprime, d > 0
}

using internal::words::u128;

std::string to_exact_string(const Rational& q, std::size_t max_digits) {
  // Terminating decimal iff the denominator is 2^a 5^b: q = n / 10^scale
  // with n = num · 2^(scale − a) · 5^(scale − b).
  const mpz_srcptr den = q.get_den().get_mpz_t();
  const unsigned long twos = mpz_scan1(den, 0);
  thread_local Integer d, n;  // scratch: their limbs stay allocated
  mpz_tdiv_q_2exp(d.get_mpz_t(), den, twos);
  const long five_power = power_of_five(d);
  if (five_power < 0) return q.get_str();
  const unsigned long fives = static_cast<unsigned long>(five_power);
  unsigned long scale = twos > fives ? twos : fives;
  if (scale > max_digits) return q.get_str();
  const mpz_srcptr num = q.get_num_mpz_t();
  if (mpz_sgn(num) == 0) return "0";
  const bool neg = mpz_sgn(num) < 0;
  std::string digits;
  // |n| below 2^127 (up to 38 digits, the certified outputs' case): in a
  // machine integer; otherwise in GMP.
  u128 small = 0;
  bool fits = mpz_size(num) <= 2 && mpz_sizeinbase(num, 2) <= 126;
  if (fits) {
    small = static_cast<u128>(mpz_getlimbn(num, 1)) << 64 | mpz_getlimbn(num, 0);
    const u128 limit = static_cast<u128>(1) << 126;
    for (unsigned long i = twos; fits && i < fives; ++i) fits = (small <<= 1) < limit;
    for (unsigned long i = fives; fits && i < twos; ++i) fits = (small *= 5) < limit;
  }
  if (fits) {  // 19-digit chunks (one 128-bit division each), then 64-bit digits
    constexpr std::uint64_t chunk = 10000000000000000000ULL;
    std::uint64_t parts[3];
    int count = 0;
    do {
      parts[count++] = static_cast<std::uint64_t>(small % chunk);
      small /= chunk;
    } while (small != 0);
    char buffer[64];
    char* const end = buffer + sizeof buffer;
    char* p = end;
    for (int k = 0; k < count; ++k) {
      std::uint64_t x = parts[k];
      const bool last = k + 1 == count;
      for (int written = 0; last ? (written == 0 || x != 0) : written < 19; ++written) {
        *--p = static_cast<char>('0' + static_cast<int>(x % 10));
        x /= 10;
      }
    }
    digits.assign(p, end);
  } else {
    if (twos < fives) mpz_mul_2exp(n.get_mpz_t(), num, fives - twos);
    else if (Integer pw; fives < twos) mpz_mul(n.get_mpz_t(), num, power(5, twos - fives, pw).get_mpz_t());
    else mpz_set(n.get_mpz_t(), num);
    // The digits of |n| (mpz_get_str writes at most sizeinbase + 2 bytes).
    digits.assign(mpz_sizeinbase(n.get_mpz_t(), 10) + 2, '\0');
    mpz_get_str(digits.data(), 10, n.get_mpz_t());
    digits.resize(std::strlen(digits.c_str()));
    if (neg) digits.erase(0, 1);
  }
  long exp10 = -static_cast<long>(scale);  // value = digits * 10^exp10
  std::size_t size = digits.size();
  while (size > 1 && digits[size - 1] == '0') {
    --size;
    ++exp10;
  }
  digits.resize(size);
  // Plain notation while it stays short, otherwise d.ddd e X (both exact).
  const long point = static_cast<long>(size) + exp10;  // digits before the point
  std::string out;
  out.reserve(size + 24);
  if (neg) out += '-';
  if (exp10 >= 0 && point <= 40) {
    out += digits;
    out.append(static_cast<std::size_t>(exp10), '0');
  } else if (exp10 < 0 && point > 0) {
    out.append(digits, 0, static_cast<std::size_t>(point));
    out += '.';
    out.append(digits, static_cast<std::size_t>(point), std::string::npos);
  } else if (exp10 < 0 && point > -6) {
    out += "0.";
    out.append(static_cast<std::size_t>(-point), '0');
    out += digits;
  } else {
    out += digits[0];
    if (size > 1) {
      out += '.';
      out.append(digits, 1, std::string::npos);
    }
    out += 'e';
    out += std::to_string(point - 1);
  }
  return out;
}

namespace {
// q rounded down (or up) to `digits` significant decimal digits: n · 10^-shift.
void directed_digits(const Rational& q, int digits, bool down, Integer& n, long& shift) {
  if (digits < 1) digits = 1;
  // Find e with 10^(e-1) <= |q| < 10^e, then scale to an integer of `digits` digits.
  Rational a = abs(q);
  long e = static_cast<long>(mpz_sizeinbase(a.get_num().get_mpz_t(), 10)) -
           static_cast<long>(mpz_sizeinbase(a.get_den().get_mpz_t(), 10));
  auto p10 = [](long k) {
    return k >= 0 ? Rational(pow10(static_cast<unsigned long>(k)))
                  : Rational(Integer(1), pow10(static_cast<unsigned long>(-k)));
  };
  while (a >= p10(e)) ++e;
  while (a < p10(e - 1)) --e;
  shift = digits - e;  // a * 10^shift has `digits` integer digits
  Rational scaled = q * p10(shift);
  // floor or ceil of scaled
  if (down)
    mpz_fdiv_q(n.get_mpz_t(), scaled.get_num().get_mpz_t(), scaled.get_den().get_mpz_t());
  else
    mpz_cdiv_q(n.get_mpz_t(), scaled.get_num().get_mpz_t(), scaled.get_den().get_mpz_t());
}
}  // namespace

int decimal_digits_for_bits(int bits) {
  return static_cast<int>(std::ceil((bits + 6) * 0.30102999566398120)) + 2;
}

Rational round_to_decimal(const Rational& q, int digits, bool down) {
  if (q == 0) return q;
  Integer n;
  long shift = 0;
  directed_digits(q, digits, down, n, shift);
  return decimal_rational(std::move(n), -shift);
}

std::string to_directed_decimal(const Rational& q, int digits, bool down) {
  if (q == 0) return "0";
  Integer n;
  long shift = 0;
  directed_digits(q, digits, down, n, shift);
  // Render as plain decimal or with an exponent when that is much shorter.
  bool neg = n < 0;
  if (neg) n = -n;
  std::string s = n.get_str();
  while (s.size() > 1 && s.back() == '0') {
    s.pop_back();
    --shift;
  }
  std::string body;
  if (shift <= 0 && -shift <= 20) {
    body = s + std::string(static_cast<std::size_t>(-shift), '0');
  } else if (shift > 0 && shift <= static_cast<long>(s.size()) + 20) {
    if (static_cast<long>(s.size()) <= shift)
      s.insert(0, static_cast<std::size_t>(shift) - s.size() + 1, '0');
    s.insert(s.size() - static_cast<std::size_t>(shift), ".");
    body = s;
  } else {
    body = s + "e" + std::to_string(-shift);
  }
  return (neg ? "-" : "") + body;
}

namespace internal {
// An MPFR number rounded down (or up) to `digits` significant decimals, as a
// rational: the value of round_to_decimal(x as a rational, digits, down), in
// integers. x = m 2^e exactly; with sh = digits − E, 10^(E−1) <= |x| < 10^E,
// the digits are floor or ceil of |x| 10^sh = A / B, where
// A = m 5^max(sh, 0) 2^max(e + sh, 0) and B = 5^max(−sh, 0) 2^max(−e − sh, 0).
Rational decimal_bound(const Integer& mantissa, long e, int digits, bool down) {
  if (mantissa == 0) return Rational(0);
  digits = std::max(digits, 1);
  thread_local Integer m, A, B;  // scratch: their limbs stay allocated
  mpz_abs(m.get_mpz_t(), mantissa.get_mpz_t());
  const bool negative = mantissa < 0;
  // First guess of E from x's binary exponent (2^(ex−1) <= |x| < 2^ex); the
  // digit count of the floor corrects it.
  const long ex = static_cast<long>(mpz_sizeinbase(m.get_mpz_t(), 2)) + e;
  long E = static_cast<long>(std::floor(static_cast<double>(ex - 1) * 0.30102999566398120)) + 1;
  Integer N;
  Integer low_scratch, high_scratch, p5;
  const Integer& low = power(10, static_cast<unsigned long>(digits - 1), low_scratch);
  const Integer& high = power(10, static_cast<unsigned long>(digits), high_scratch);
  for (int guard = 0;; ++guard) {
    if (guard > 8) throw Internal_error("decimal_bound: no decimal exponent found");
    const long sh = digits - E;
    mpz_mul(A.get_mpz_t(), m.get_mpz_t(), power(5, static_cast<unsigned long>(std::max(sh, 0L)), p5).get_mpz_t());
    mpz_mul_2exp(A.get_mpz_t(), A.get_mpz_t(), static_cast<mp_bitcnt_t>(std::max(e + sh, 0L)));
    const auto shift = static_cast<mp_bitcnt_t>(std::max(-e - sh, 0L));
    bool exact;
    if (sh >= 0) {  // B = 2^shift: N = floor(A / B) by a shift
      mpz_fdiv_q_2exp(N.get_mpz_t(), A.get_mpz_t(), shift);
      exact = mpz_divisible_2exp_p(A.get_mpz_t(), shift) != 0;
    } else {
      mpz_mul_2exp(B.get_mpz_t(), power(5, static_cast<unsigned long>(-sh), p5).get_mpz_t(), shift);
      mpz_fdiv_q(N.get_mpz_t(), A.get_mpz_t(), B.get_mpz_t());  // A, B > 0
      exact = mpz_divisible_p(A.get_mpz_t(), B.get_mpz_t()) != 0;
    }
    if (N < low) { --E; continue; }
    if (N >= high) { ++E; continue; }
    // |x| rounded toward zero is N; away from zero N + 1 unless exact.
    if (!exact && down == negative) N += 1;
    if (negative) N = -N;
    return decimal_rational(std::move(N), -sh);
  }
}

Rational decimal_bound(mpfr_srcptr x, int digits, bool down) {
  if (mpfr_zero_p(x)) return Rational(0);
  if (!mpfr_number_p(x)) throw Internal_error("decimal_bound of a non-finite number");
  thread_local Integer m;
  const long e = static_cast<long>(mpfr_get_z_2exp(m.get_mpz_t(), x));
  return decimal_bound(m, e, digits, down);
}

void words::set_quotient_2_5(Rational& out, i128 num, unsigned long twos, unsigned long fives) {
  const bool negative = num < 0;
  u128 u = magnitude(num);
  if (u == 0) {
    twos = fives = 0;
  } else {
    const auto low = static_cast<std::uint64_t>(u);
    const unsigned long zeros =
        low != 0 ? static_cast<unsigned long>(__builtin_ctzll(low))
                 : 64 + static_cast<unsigned long>(__builtin_ctzll(static_cast<std::uint64_t>(u >> 64)));
    const unsigned long shift = std::min(zeros, twos);
    u >>= shift;
    twos -= shift;
    while (fives > 0 && divisible_by_5(u)) {
      u *= inverse_of_5;  // u / 5, exact
      --fives;
    }
  }
  set_integer(mpq_numref(out.get_mpq_t()), u, negative);
  // 5^fives 2^twos: in 127 bits (5^a < 2^(2.33 a)) directly, else in GMP
  const mpz_ptr den = mpq_denref(out.get_mpq_t());
  static const auto five_to = [] {
    std::array<u128, 55> t{};
    t[0] = 1;
    for (std::size_t i = 1; i < t.size(); ++i) t[i] = t[i - 1] * 5;
    return t;
  }();
  if (fives < five_to.size() && 7 * fives / 3 + 1 + twos <= 126) {
    set_integer(den, five_to[fives] << twos, false);
    return;
  }
  Integer p;
  mpz_mul_2exp(den, power(5, fives, p).get_mpz_t(), twos);
}

void words::set_decimal(Rational& r, i128 N, long sh) {
  if (N != 0 && sh > 0) {
    set_quotient_2_5(r, N, static_cast<unsigned long>(sh), static_cast<unsigned long>(sh));
    return;
  }
  const mpz_ptr num = mpq_numref(r.get_mpq_t());
  set_integer(num, N);
  mpz_set_ui(mpq_denref(r.get_mpq_t()), 1);
  if (N != 0 && sh < 0) {
    Integer p;
    mpz_mul(num, num, power(10, static_cast<unsigned long>(-sh), p).get_mpz_t());
  }
}

}  // namespace internal

double to_nearest_double(const Rational& q) {
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDN);
  double d = mpfr_get_d(f, MPFR_RNDN);
  mpfr_clear(f);
  return d;
}

Rational exact_rational(double x) {
  Rational q;
  mpq_set_d(q.get_mpq_t(), x);
  return q;
}

}  // namespace ponyx
