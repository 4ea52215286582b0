// The CSV number format (io::append_number, std::to_chars) against the snprintf("%.12g") it
// replaced: every output file must keep its bytes, so the two must agree on every double,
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

TEST_CASE("append_number appends to what is there", "[io][format]") {
  std::string out = "t,";
  obs_track::io::append_number(out, 0.2);
  obs_track::io::append_number(out, -1e-9);
  CHECK(out == "t,0.2-1e-09");
}
