// The CSV number format (io::append_number: io::format_general12's exact integer path, and
// std::to_chars outside its range) against the snprintf("%.12g") it replaced: every output file must keep its bytes, so the two must agree on every double,
// edge cases included. A difference in one digit, an exponent's form or a sign of zero or NaN
// would change every timeseries.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include "obs_track/io/results_csv.hpp"

namespace {

std::string with_printf(double v) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::string(buf, static_cast<std::size_t>(n));
}

std::string with_append(double v) {
  std::string out;
  obs_track::io::append_number(out, v);
  return out;
}

}  // namespace

TEST_CASE("append_number writes exactly what snprintf(\"%.12g\") writes", "[io][format]") {
  using L = std::numeric_limits<double>;
  std::vector<double> edge = {0.0, -0.0, 1.0, -1.0, 1e-5, 1e-4, 9.99999999999e-5, 1e16, 1e15, 1e12, 999999999999.0,
                              999999999999.5, 1e11, 123456789012.0, 0.1, 0.2, 0.3, 1.0 / 3.0, 2.0 / 3.0, 5e-324,
                              -5e-324, 2.2250738585072014e-308, 2.225073858507201e-308, L::denorm_min(), L::min(),
                              L::max(), -L::max(), L::epsilon(), L::infinity(), -L::infinity(), L::quiet_NaN(),
                              -L::quiet_NaN(), 0.5, 1.5, 2.5, 0.125, 1e-7, 1e100, 1e-100, 1e300, 1.25e-310};
  for (long i = -100; i <= 100; ++i) edge.push_back(static_cast<double>(i));
  for (long i = 1; i < 1L << 53; i *= 7) edge.push_back(static_cast<double>(i));
  for (int e = -320; e <= 308; ++e) edge.push_back(std::pow(10.0, e));
  // Halfway cases at the 12th digit (round-half-even in binary decides).
  for (int k = 0; k < 200; ++k) edge.push_back((static_cast<double>(k) + 0.5) * 1e-11 + 1.0);
  for (double v : edge) {
    INFO("value " << with_printf(v));
    REQUIRE(with_append(v) == with_printf(v));
  }
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> uniform(-1e3, 1e3);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 200000; ++i) {
    // Random bit patterns cover every exponent, subnormals and NaN payloads; uniform values
    // cover the ranges a run writes.
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    INFO("bits " << b);
    REQUIRE(with_append(v) == with_printf(v));
    const double u = uniform(rng);
    REQUIRE(with_append(u) == with_printf(u));
  }
}

TEST_CASE("append_number agrees with snprintf(\"%.12g\") across its exact integer path", "[io][format]") {
  // format_general12 computes the 12 digits itself for 2^-36 <= |v| < 2^39: every binary
  // exponent of that range with random mantissas, the values next to every power of ten and to
  // the carries (9.99999999999|5), and exact halfway cases at the 12th digit (ties to even).
  std::mt19937_64 rng(15);
  std::uniform_int_distribution<std::uint64_t> mantissa(0, (std::uint64_t{1} << 52) - 1);
  std::vector<double> values;
  for (int e = -40; e <= 42; ++e)
    for (int i = 0; i < 6000; ++i) {
      const std::uint64_t b = (static_cast<std::uint64_t>(e + 1023) << 52) | mantissa(rng);
      double v;
      std::memcpy(&v, &b, sizeof v);
      values.push_back(v);
      values.push_back(-v);
    }
  for (int e = -13; e <= 13; ++e) {
    const double p = std::pow(10.0, e);
    double up = p, down = p;
    for (int k = 0; k < 40; ++k) {
      values.push_back(up);
      values.push_back(down);
      up = std::nextafter(up, 1e300);
      down = std::nextafter(down, 0.0);
    }
    for (int k = 1; k <= 60; ++k) values.push_back(p * (1.0 - k * 1e-13));  // 9.99999999999|5 carries
  }
  for (std::int64_t k = 0; k < 4000; ++k) {
    // k + 1/2 at the 12th digit, exact in binary: 123456789012.5, and halves of halves further down.
    values.push_back(static_cast<double>(100000000000LL + 7919 * k) + 0.5);
    values.push_back((static_cast<double>(100000000000LL + 7919 * k) + 0.5) / 1024.0);
    values.push_back(static_cast<double>(100000000000LL + 7919 * k) * 0.25 + 0.125);
  }
  std::uniform_real_distribution<double> run_range(-50.0, 50.0);
  for (int i = 0; i < 100000; ++i) values.push_back(run_range(rng));
  for (double v : values) {
    INFO("value " << with_printf(v));
    REQUIRE(with_append(v) == with_printf(v));
  }
}

TEST_CASE("append_number appends to what is there", "[io][format]") {
  std::string out = "t,";
  obs_track::io::append_number(out, 0.2);
  obs_track::io::append_number(out, -1e-9);
  CHECK(out == "t,0.2-1e-09");
}
