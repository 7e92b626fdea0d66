// SPDX-License-Identifier: LGPL-3.0-or-later
// Exact numbers and instance parsing (docs/cli.md "The instance").
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>

#include "io/parse.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ponyx {
namespace {

Rational parsed(const std::string& s) {
  Rational r;
  std::string why;
  EXPECT_TRUE(parse_rational(s, r, why)) << s << ": " << why;
  return r;
}

TEST(Number, ExactDecimalAndFractions) {
  EXPECT_EQ(parsed("0.1"), Rational(1, 10));  // not the double nearest 0.1
  EXPECT_EQ(parsed("-12.5e-3"), Rational(-1, 80));
  EXPECT_EQ(parsed("1E2"), 100);
  EXPECT_EQ(parsed("+3"), 3);
  EXPECT_EQ(parsed("6/4"), Rational(3, 2));
  EXPECT_EQ(parsed("-1/3"), Rational(-1, 3));
  EXPECT_EQ(parsed("1e-30") * Rational(Integer("1000000000000000000000000000000")), 1);
  Rational forty(Integer("1234567890123456789012345678901234567890"),
                 Integer("10000000000000000000000000000000000000000"));
  forty.canonicalize();
  EXPECT_EQ(parsed("0.1234567890123456789012345678901234567890"), forty);
}

TEST(Number, Rejects) {
  for (const char* s : {"", "NaN", "nan", "Infinity", "-Infinity", "inf", "0x10", "1.", ".5",
                        "1.2.3", "1e", "1e+", "1/0", "1/-2", "a/b", " 1", "1 ", "--1", "1e99999",
                        "1/2/3", "1,5"}) {
    Rational r;
    std::string why;
    EXPECT_FALSE(parse_rational(s, r, why)) << "accepted '" << s << "'";
    EXPECT_FALSE(why.empty());
  }
}

TEST(Number, Printing) {
  EXPECT_EQ(to_exact_string(Rational(1, 8)), "0.125");
  EXPECT_EQ(to_exact_string(Rational(-5, 2)), "-2.5");
  EXPECT_EQ(to_exact_string(Rational(1, 3)), "1/3");
  EXPECT_EQ(to_exact_string(Rational(7)), "7");
  // Directed rounding gives true bounds.
  Rational third(1, 3);
  Rational lo = parsed(to_directed_decimal(third, 5, true));
  Rational hi = parsed(to_directed_decimal(third, 5, false));
  EXPECT_LT(lo, third);
  EXPECT_GT(hi, third);
  EXPECT_EQ(lo, Rational(33333, 100000));
  Rational neg = -third;
  EXPECT_LT(parsed(to_directed_decimal(neg, 3, true)), neg);
  EXPECT_GT(parsed(to_directed_decimal(neg, 3, false)), neg);
  EXPECT_EQ(to_nearest_double(Rational(1, 10)), 0.1);
}

// The gcd-free canonical forms (decimal_rational, the short-literal path of
// parse_rational, to_exact_string's 2^a 5^b test, relative_width_at_most in
// integers) against GMP's gcd-based canonicalisation and rational arithmetic.
TEST(Number, GcdFreeFormsAgreeWithGmp) {
  std::mt19937_64 rng(8080);
  auto pow10 = [](unsigned long k) { Integer p; mpz_ui_pow_ui(p.get_mpz_t(), 10, k); return p; };
  for (int i = 0; i < 4000; ++i) {
    // mantissas with trailing zeros and factors 2, 5 (the cancellations)
    Integer n(static_cast<unsigned long>(rng() % 1000000007));
    n *= Integer(static_cast<unsigned long>(1 + rng() % 4)) * pow10(rng() % 4);
    if (i % 3 == 0) n = n * n * n + 1;
    if (rng() % 2) n = -n;
    const long exp10 = static_cast<long>(rng() % 61) - 40;
    Rational expected = exp10 >= 0 ? Rational(n * pow10(static_cast<unsigned long>(exp10)))
                                   : Rational(n, pow10(static_cast<unsigned long>(-exp10)));
    expected.canonicalize();
    const Rational got = decimal_rational(n, exp10);
    ASSERT_EQ(got, expected) << n << "e" << exp10;
    ASSERT_EQ(mpz_cmp(got.get_num().get_mpz_t(), expected.get_num().get_mpz_t()), 0);
    ASSERT_EQ(mpz_cmp(got.get_den().get_mpz_t(), expected.get_den().get_mpz_t()), 0);
    // text: the literal n e exp10, parsed; and printed back exactly
    const std::string literal = n.get_str() + "e" + std::to_string(exp10);
    ASSERT_EQ(parsed(literal), expected) << literal;
    ASSERT_EQ(parsed(to_exact_string(expected)), expected) << to_exact_string(expected);
    // a non-terminating neighbour prints as p/q
    const Rational third = expected + Rational(1, 3 * (1 + static_cast<long>(rng() % 50)) * 7);
    ASSERT_EQ(parsed(to_exact_string(third)), third);
    ASSERT_EQ(to_exact_string(third), third.get_str());
    // relative width, at the boundary 2^-bits and on both sides of 0
    if (expected != 0) {
      const int bits = static_cast<int>(rng() % 80);
      Rational w = abs(expected);
      mpq_div_2exp(w.get_mpq_t(), w.get_mpq_t(), static_cast<mp_bitcnt_t>(bits));
      Certified_number c;
      for (const Rational& width : {w, Rational(w * Rational(99, 100)), Rational(w * Rational(101, 100))}) {
        if (expected > 0) { c.lower = expected; c.upper = expected + width; }
        else { c.upper = expected; c.lower = expected - width; }
        const bool expect = width <= w;  // (upper − lower) <= min(|lower|, |upper|) 2^-bits
        ASSERT_EQ(c.relative_width_at_most(bits), expect) << expected << " " << bits;
      }
    }
  }
  // the machine-integer digits: 19-digit chunks with inner zeros, and past 2^126
  EXPECT_EQ(to_exact_string(Rational(Integer("100000000000000000005"), 100)), "1000000000000000000.05");
  EXPECT_EQ(to_exact_string(Rational(Integer("-30000000000000000000000000000000000007"), Integer(1) << 20)),
            "-28610229492187500000000000000000.00000667572021484375");
  EXPECT_EQ(to_exact_string(Rational(Integer("85070591730234615865843651857942052863"))),  // 2^126 - 1
            "85070591730234615865843651857942052863");
  EXPECT_EQ(to_exact_string(Rational(Integer("-85070591730234615865843651857942052865"), 8)),  // GMP
            "-10633823966279326983230456482242756608.125");
  EXPECT_EQ(to_exact_string(Rational(1, 5 * 5 * 5 * 3)), "1/375");
  EXPECT_EQ(to_exact_string(Rational(3, 2 * 2 * 5 * 5 * 5)), "0.006");
  EXPECT_EQ(parsed("1234567890123456789"), Rational(Integer("1234567890123456789")));
  EXPECT_EQ(parsed("-0.00000000000000000001"), Rational(Integer(-1), pow10(20)));
}

TEST(Instance, ParsesInterfaceExample) {
  Instance in = parse_instance(R"({
    "source": [0, 0], "destination": [1, 0],
    "robots": [{"id": "slow", "position": [0, 0], "speed": "1/3"},
               {"id": "fast", "position": ["1.5", -2], "speed": 1}]})");
  ASSERT_EQ(in.robots.size(), 2u);
  EXPECT_EQ(in.robots[0].speed, Rational(1, 3));
  EXPECT_EQ(in.robots[1].position.x, Rational(3, 2));
  EXPECT_EQ(in.robots[1].position.y, -2);
  EXPECT_EQ(in.robots[1].id, "fast");
}

TEST(Instance, DefaultIdsAndExactLiterals) {
  Instance in = parse_instance(
      R"({"source":[0.1,1e-9],"destination":[123456789012345678901234567890,0],)"
      R"("robots":[{"position":[0,0],"speed":2},{"position":[1,1],"speed":0.3}]})");
  EXPECT_EQ(in.robots[0].id, "r0");
  EXPECT_EQ(in.robots[1].id, "r1");
  EXPECT_EQ(in.source.x, Rational(1, 10));
  EXPECT_EQ(in.source.y, Rational(1, 1000000000));
  EXPECT_EQ(in.destination.x, Rational(Integer("123456789012345678901234567890")));
  EXPECT_EQ(in.robots[1].speed, Rational(3, 10));
}

// Every malformed input is an Input_error whose message names the field.
TEST(Instance, MalformedInputsNameTheField) {
  const std::string ok_robot = R"({"position":[0,0],"speed":1})";
  struct Bad {
    std::string json, expect;
  };
  std::vector<Bad> bad = {
      {"", "malformed JSON"},
      {"{", "malformed JSON"},
      {"[]", "expected a JSON object"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[)" + ok_robot + "]} trailing", "malformed JSON"},
      {R"({"destination":[1,0],"robots":[)" + ok_robot + "]}", "source: missing"},
      {R"({"source":[0,0],"robots":[)" + ok_robot + "]}", "destination: missing"},
      {R"({"source":[0,0],"destination":[1,0]})", "robots: missing"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[]})", "robots: at least one"},
      {R"({"source":[0,0],"destination":[1,0],"robots":{}})", "robots: expected an array"},
      {R"({"source":[0,0,0],"destination":[1,0],"robots":[)" + ok_robot + "]}", "source: expected [x, y]"},
      {R"({"source":[0],"destination":[1,0],"robots":[)" + ok_robot + "]}", "source: expected [x, y]"},
      {R"({"source":"0,0","destination":[1,0],"robots":[)" + ok_robot + "]}", "source: expected [x, y]"},
      {R"({"source":[NaN,0],"destination":[1,0],"robots":[)" + ok_robot + "]}", "malformed JSON"},
      {R"({"source":["NaN",0],"destination":[1,0],"robots":[)" + ok_robot + "]}", "source[0]"},
      {R"({"source":[0,"Infinity"],"destination":[1,0],"robots":[)" + ok_robot + "]}", "source[1]"},
      {R"({"source":[0,null],"destination":[1,0],"robots":[)" + ok_robot + "]}", "source[1]: expected a number"},
      {R"({"source":[0,true],"destination":[1,0],"robots":[)" + ok_robot + "]}", "source[1]"},
      {R"({"source":[0,0],"destination":[1,"1/0"],"robots":[)" + ok_robot + "]}", "destination[1]: zero denominator"},
      // A number literal beyond the double range is refused by the JSON
      // lexer (write it as a string to keep it exact): the message quotes it.
      {R"({"source":[0,0],"destination":[1e99999,0],"robots":[)" + ok_robot + "]}", "number overflow parsing '1e99999'"},
      {R"({"source":[0,0],"destination":["1e99999",0],"robots":[)" + ok_robot + "]}", "destination[0]: "},
      {R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0]}]})", "robots[0].speed: missing"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[{"speed":1}]})", "robots[0].position: missing"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[)" + ok_robot + R"(,{"position":[0,0],"speed":0}]})", "robots[1].speed: must be positive"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":-2}]})", "robots[0].speed: must be positive"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":"fast"}]})", "robots[0].speed"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1,"sped":2}]})", "robots[0].sped: unknown field"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[)" + ok_robot + R"(],"robot":[]})", "robot: unknown field"},
      {R"({"source":[0,0],"source":[1,1],"destination":[1,0],"robots":[)" + ok_robot + "]}", "source: duplicate field"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[{"id":"a","position":[0,0],"speed":1},{"id":"a","position":[0,0],"speed":1}]})", "robots[1].id: duplicate id"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[{"id":7,"position":[0,0],"speed":1}]})", "robots[0].id: expected a string"},
      // a default id (r1) equal to an explicit one
      {R"({"source":[0,0],"destination":[1,0],"robots":[{"id":"r1","position":[0,0],"speed":1},{"position":[2,0],"speed":2}]})", "robots[1].id: duplicate id 'r1'"},
      {R"({"source":[0,0],"destination":[1,0],"robots":[3]})", "robots[0]: expected an object"},
      {std::string(100, '[') + std::string(100, ']'), "nested deeper"},
  };
  for (const Bad& b : bad) {
    EXPECT_FALSE(internal::parse_plain_instance(b.json, {})) << "plain path accepted: " << b.json;
    try {
      parse_instance(b.json);
      ADD_FAILURE() << "accepted: " << b.json;
    } catch (const Input_error& e) {
      EXPECT_NE(std::string(e.what()).find(b.expect), std::string::npos)
          << "message '" << e.what() << "' lacks '" << b.expect << "'";
    }
  }
}

// The one-pass reader of the plain shape (io.cpp's Plain_reader) against the
// tree parser: on valid texts of every form it reads the same instance (or
// leaves it to the tree parser), and on 60 000 random mutations of them it
// never returns an instance the tree parser rejects or reads differently.
TEST(Instance, PlainReaderAgreesWithTheTreeParser) {
  const std::vector<std::string> valid = {
      R"({"source":[0,0],"destination":[1,0],"robots":[{"id":"slow","position":[0,0],"speed":"1/3"},{"id":"fast","position":["1.5",-2],"speed":1}]})",
      R"( { "robots" : [ {"speed": 2.5, "position": [ -0.125 , 3 ] } , {"position":[1,1],"speed":"7"} ] ,
          "destination" : [ "10" , "-2.75" ], "source": [0.5, -0] } )",
      R"({"source":["-1/7","2"],"destination":[100,200],"robots":[{"position":[0,1],"speed":"0.001"}]})",
      R"({"source":[0,0],"destination":[1,0],"robots":[{"id":"a b","position":[12345678901234567890123,0.0000000000000000000001],"speed":3}]})",
      R"({"source":[0,0],"destination":[1e3,0],"robots":[{"position":[0,0],"speed":1}]})",
      R"({"source":[0,0],"destination":[1,0],"robots":[{"position":[0,0],"speed":1}],"name":"x"})",
      R"({"source":[0,0],"destination":[1,0],"robots":[{"id":"é","position":[0,0],"speed":1}]})",
      R"({"source":[0,0],"destination":[1,0],"robots":[{"id":"r0","position":[0,0],"speed":1},{"position":[2,0],"speed":2}]})",
  };
  int plain = 0;
  for (const std::string& text : valid) {
    const Instance tree = internal::parse_instance_tree(text, {});
    if (const auto p = internal::parse_plain_instance(text, {})) {
      EXPECT_EQ(*p, tree) << text;
      ++plain;
    }
  }
  EXPECT_GE(plain, 4);  // the plain forms; exponents, extra keys and escapes go to the tree
  std::mt19937_64 g(99);
  const std::string alphabet = "{}[],:\" 0123456789.-+eE/abcdefghijklmnopqrstuvwxyz\\\t\n";
  int accepted = 0, mutated = 0;
  for (int i = 0; i < 60000; ++i) {
    std::string t = valid[g() % valid.size()];
    for (int m = 1 + static_cast<int>(g() % 3); m-- > 0;) {
      const std::size_t at = g() % (t.size() + 1);
      const char c = alphabet[g() % alphabet.size()];
      switch (g() % 3) {
        case 0: if (at < t.size()) t.erase(at, 1); break;
        case 1: t.insert(at, 1, c); break;
        default: if (at < t.size()) t[at] = c;
      }
    }
    ++mutated;
    const auto p = internal::parse_plain_instance(t, {});
    if (!p) continue;
    ++accepted;
    try {
      EXPECT_TRUE(*p == internal::parse_instance_tree(t, {})) << t;
    } catch (const Input_error& e) {
      ADD_FAILURE() << "plain path accepted what the tree parser rejects (" << e.what() << "): " << t;
    }
  }
  std::cout << "  mutations: " << mutated << ", read by the plain path: " << accepted << "\n";
  EXPECT_GT(accepted, 1000);
  // depth limit below the plain shape's depth: the tree parser decides
  Parse_limits shallow;
  shallow.max_depth = 3;
  EXPECT_FALSE(internal::parse_plain_instance(valid[0], shallow));
  EXPECT_THROW(parse_instance(valid[0], shallow), Input_error);
}

// The tree parser reads the robots as their objects close: the robot limit
// stops the parse at once (the text past it is never read, so a syntax error
// there is not the message), while every other message and its precedence is
// as on a whole tree: root fields, source, destination, then the robots in
// array order, a repeated id before its robot's position and speed.
TEST(Instance, RobotsAreReadAsTheyArrive) {
  auto fleet = [](std::size_t n, const std::string& extra_robot = "") {
    std::string s = R"({"source":[0,0],"destination":[1,0],"robots":[)";
    for (std::size_t i = 0; i < n; ++i)
      s += (i ? "," : "") + std::string(R"({"id":"r)") + std::to_string(i) +
           R"(","position":[)" + std::to_string(i) + R"(,1],"speed":2})";
    return s + extra_robot;
  };
  auto message = [](const std::string& text, const Parse_limits& limits = {}) {
    try {
      parse_instance(text, limits);
    } catch (const Input_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  Parse_limits five;
  five.max_robots = 5;
  EXPECT_EQ(message(fleet(6) + ", {{{ not JSON", five), "robots: more than 5 robots");
  EXPECT_EQ(message(fleet(5) + "]}", five), "accepted");
  EXPECT_EQ(message(fleet(5) + ", 7]}", five), "robots: more than 5 robots");
  // A syntax error anywhere still outranks the robots' own errors.
  EXPECT_NE(message(fleet(40, R"(,{"position":[0,0],"speed":0}] x)")).find("malformed JSON"),
            std::string::npos);
  // An unknown root field after the robots outranks their errors.
  EXPECT_EQ(message(fleet(40, R"(,{"position":[0,0],"speed":0}],"zzz":1})")), "zzz: unknown field");
  EXPECT_EQ(message(fleet(40, R"(,{"position":[0,0],"speed":0}]})")),
            "robots[40].speed: must be positive, got 0");
  // Beyond 16 robots (the hashed check): the first repeat, before the same
  // robot's bad position, after an earlier robot's bad speed.
  EXPECT_EQ(message(fleet(40, R"(,{"id":"r3","position":[0],"speed":1}]})")),
            "robots[40].id: duplicate id 'r3'");
  EXPECT_EQ(message(fleet(40, R"(,{"id":"x","position":[0,0],"speed":-1},{"id":"r3","position":[0,0],"speed":1}]})")),
            "robots[40].speed: must be positive, got -1");
  EXPECT_EQ(message(fleet(40, R"(,{"id":"r39","position":[0,0],"speed":1},{"id":"r2","position":[0,0],"speed":1}]})")),
            "robots[40].id: duplicate id 'r39'");
  // A default id repeating an explicit one beyond 16 robots.
  EXPECT_EQ(message(fleet(40, R"(,{"id":"r41","position":[0,0],"speed":1},{"position":[0,0],"speed":1}]})")),
            "robots[41].id: duplicate id 'r41'");
  // The plain reader takes large fleets too, and reads what the tree reads.
  const std::string big = fleet(3000) + "]}";
  const auto plain = internal::parse_plain_instance(big, {});
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->robots.size(), 3000u);
  EXPECT_TRUE(*plain == internal::parse_instance_tree(big, {}));
  EXPECT_FALSE(internal::parse_plain_instance(fleet(3000, R"(,{"id":"r2999","position":[0,0],"speed":1}]})"), {}));
  // validate_instance names the same first offence.
  Instance in = *plain;
  in.robots[2000].id = "r17";
  in.robots[2500].speed = 0;
  try {
    validate_instance(in);
    ADD_FAILURE() << "repeated id accepted";
  } catch (const Input_error& e) {
    EXPECT_EQ(std::string(e.what()), "robots[2000].id: duplicate id 'r17'");
  }
  in.robots[1500].speed = -3;
  EXPECT_THROW(validate_instance(in), Input_error);
  try {
    validate_instance(in);
  } catch (const Input_error& e) {
    EXPECT_EQ(std::string(e.what()), "robots[1500].speed: must be positive, got -3");
  }
}

// nlohmann's messages quote the input read so far ("last read: '...'"): up
// to all of it; ponyx's message stays one short line.
TEST(Instance, SyntaxErrorMessagesStayShort) {
  const std::string text = R"({"source":[0,0],"destination":[1,0],"robots":[{"id":")" + std::string(100000, 'x');
  try {
    parse_instance(text);
    ADD_FAILURE() << "accepted";
  } catch (const Input_error& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos);
  }
}

TEST(Instance, HugeNestingIsAnErrorNotACrash) {
  std::string deep(1000000, '[');
  EXPECT_THROW(parse_instance(deep), Input_error);
}

}  // namespace
}  // namespace ponyx
