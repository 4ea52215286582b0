// Our Gaussian draws: fixed for a seed (same on every standard library), and standard normal.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/math/gaussian.hpp"

using namespace obs_track;

TEST_CASE("mt19937_64 is the standard's engine", "[gaussian]") {
  // The C++ standard fixes the 10000th output of a default-seeded mt19937_64.
  std::mt19937_64 e;
  e.discard(9999);
  CHECK(e() == 9981545732273789042ULL);
}

TEST_CASE("first Gaussian draws for seed 1 are fixed", "[gaussian]") {
  // Golden values produced by this implementation (Box-Muller over mt19937_64). A change here
  // changes every result of the project: update the golden tables with it, deliberately.
  GaussianStream g(derive_stream_seed(1, 1));
  const double expected[] = {-0.28209055935497113, -0.52156347548564852, 0.10155342880730746,
                             0.98410074358378963, -0.22143369984429165, -0.29377522530456901};
  for (double e : expected) CHECK(g.next() == Approx(e).epsilon(1e-13));
}

TEST_CASE("Gaussian draws have zero mean and unit variance", "[gaussian]") {
  GaussianStream g(12345);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = g.next();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
  }
  CHECK(std::abs(sum / n) < 5.0 / std::sqrt(n));
  CHECK(std::abs(sum2 / n - 1.0) < 0.015);
  CHECK(std::abs(sum4 / n - 3.0) < 0.08);  // kurtosis of a normal
}

TEST_CASE("stream seeds differ by purpose and by seed", "[gaussian]") {
  CHECK(derive_stream_seed(1, 1) != derive_stream_seed(1, 2));
  CHECK(derive_stream_seed(1, 1) != derive_stream_seed(2, 1));
  CHECK(derive_stream_seed(1, 1) == derive_stream_seed(1, 1));
}
