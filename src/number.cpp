#include <ponyx/number.hpp>

#include <mpfr.h>

#include <cctype>
#include <cmath>

namespace ponyx {

namespace {
bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

Integer pow10(unsigned long e) {
  Integer r;
  mpz_ui_pow_ui(r.get_mpz_t(), 10, e);
  return r;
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
  Integer mant;
  mant.set_str(std::string(int_part) + std::string(frac_part), 10);
  exponent -= static_cast<long>(frac_part.size());
  if (neg) mant = -mant;
  if (exponent >= 0)
    out = Rational(mant * pow10(static_cast<unsigned long>(exponent)));
  else
    out = Rational(mant, pow10(static_cast<unsigned long>(-exponent)));
  out.canonicalize();
  return true;
}

std::string to_exact_string(const Rational& q, std::size_t max_digits) {
  // Terminating decimal iff the denominator is 2^a 5^b: q = n / 10^scale.
  Integer d = q.get_den();
  unsigned long twos = mpz_remove(d.get_mpz_t(), d.get_mpz_t(), Integer(2).get_mpz_t());
  unsigned long fives = mpz_remove(d.get_mpz_t(), d.get_mpz_t(), Integer(5).get_mpz_t());
  unsigned long scale = twos > fives ? twos : fives;
  if (d != 1 || scale > max_digits) return q.get_str();
  Integer n = q.get_num() * pow10(scale) / q.get_den();  // exact
  if (n == 0) return "0";
  bool neg = n < 0;
  if (neg) n = -n;
  std::string digits = n.get_str();
  long exp10 = -static_cast<long>(scale);  // value = digits * 10^exp10
  while (digits.size() > 1 && digits.back() == '0') {
    digits.pop_back();
    ++exp10;
  }
  // Plain notation while it stays short, otherwise d.ddd e X (both exact).
  long point = static_cast<long>(digits.size()) + exp10;  // digits before the point
  std::string out;
  if (exp10 >= 0 && point <= 40) {
    out = digits + std::string(static_cast<std::size_t>(exp10), '0');
  } else if (exp10 < 0 && point > 0) {
    out = digits.substr(0, static_cast<std::size_t>(point)) + "." +
          digits.substr(static_cast<std::size_t>(point));
  } else if (exp10 < 0 && point > -6) {
    out = "0." + std::string(static_cast<std::size_t>(-point), '0') + digits;
  } else {
    out = digits.substr(0, 1);
    if (digits.size() > 1) out += "." + digits.substr(1);
    out += "e" + std::to_string(point - 1);
  }
  return (neg ? "-" : "") + out;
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
  Rational r = shift >= 0 ? Rational(n, pow10(static_cast<unsigned long>(shift)))
                          : Rational(n * pow10(static_cast<unsigned long>(-shift)));
  r.canonicalize();
  return r;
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
