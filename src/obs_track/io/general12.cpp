#include "obs_track/io/general12.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace obs_track::io {

namespace {

// GCC and Clang have a 128-bit integer on 64-bit targets; __extension__ says we mean it.
__extension__ typedef unsigned __int128 u128;

constexpr std::array<u128, 23> kPow10 = [] {
  std::array<u128, 23> p{};
  p[0] = 1;
  for (std::size_t i = 1; i < p.size(); ++i) p[i] = p[i - 1] * 10;
  return p;
}();

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint32_t power100(int i) { return i == 0 ? 1 : i == 1 ? 100 : 10000; }

constexpr std::uint64_t kLeast12 = 100'000'000'000ULL;  // 10^11: the least 12-digit integer

char* general12_by_library(char* out, double value) {
  // std::to_chars in general format with a precision is specified as printf's "%.*g" in the
  // C locale.
  return std::to_chars(out, out + kGeneral12BufferChars, value, std::chars_format::general, 12).ptr;
}

// round(m 2^-s 10^p), ties to even, exactly: m < 2^53, s in [14, 88], p in [0, 22], so the
// product fits in 126 bits. printf rounds the exact binary value the same way.
std::uint64_t scaled_rounded(std::uint64_t m, int s, int p) {
  const u128 n = static_cast<u128>(m) * kPow10[static_cast<std::size_t>(p)];
  const u128 q = n >> s;
  const u128 rest = n - (q << s), half = static_cast<u128>(1) << (s - 1);
  std::uint64_t d = static_cast<std::uint64_t>(q);
  if (rest > half || (rest == half && (d & 1U) != 0)) ++d;
  return d;
}

}  // namespace

char* format_general12(char* out, double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  // |value| = m 2^e with 2^(e + 52) <= |value| < 2^(e + 53). The exact integer path below takes
  // 2^-36 <= |value| < 2^39 (1.5e-11 to 5.5e11, where a run's numbers are); subnormals,
  // infinities, NaNs and the rest go to the library.
  if ((bits << 1) == 0) {  // +-0, frequent in a timeseries (an idle barrier's slack): "0", "-0"
    if ((bits >> 63) != 0) *out++ = '-';
    *out++ = '0';
    return out;
  }
  const int e2 = biased - 1075 + 52;
  if (biased == 0 || biased == 0x7ff || e2 < -36 || e2 >= 39) return general12_by_library(out, value);
  const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
  const int s = 52 - e2;  // value = m 2^-s, s in [14, 88]

  // The decimal exponent X of "%.12e": floor(log10 |value|) is floor(e2 log10 2) or one more
  // (78913 / 2^18 is log10 2 to 6e-7, exact in floor for |e2| < 1650), and rounding to 12
  // digits can carry into one more.
  int x = (e2 * 78913) >> 18;
  std::uint64_t digits = scaled_rounded(m, s, 11 - x);
  while (digits >= 10 * kLeast12) {
    // Either x was one too small, or the rounding carried (9.999999999995 -> 10.0000000000);
    // in both cases the 12 digits of the next exponent are 10^11 (a carry) or computed anew.
    if (digits == 10 * kLeast12) {
      digits = kLeast12;
      ++x;
      break;
    }
    ++x;
    digits = scaled_rounded(m, s, 11 - x);
  }
  // Here x <= 11: |value| < 2^39 < 10^12 - 1/2, so no carry reaches 10^12, where "%g" would
  // switch to the exponent form.

  // The 12 digits, two at a time; d has room for the fixed-size copies below.
  char d[32];
  std::memset(d + 12, '0', sizeof d - 12);
  const auto hi = static_cast<std::uint32_t>(digits / 1000000), lo = static_cast<std::uint32_t>(digits % 1000000);
  for (int i = 2; i >= 0; --i) {
    const std::uint32_t h = hi / power100(i) % 100, l = lo / power100(i) % 100;
    std::memcpy(d + 4 - 2 * i, kDigitPairs + 2 * h, 2);
    std::memcpy(d + 10 - 2 * i, kDigitPairs + 2 * l, 2);
  }
  int significant = 12;  // "%g" drops trailing zeros, and the point when none is left
  while (significant > 1 && d[significant - 1] == '0') --significant;

  if ((bits >> 63) != 0) *out++ = '-';
  if (x < -4) {
    // "%g" writes the exponent form when X < -4: d.ddde-XX (here 5 <= -X <= 11).
    *out++ = d[0];
    if (significant > 1) {
      *out++ = '.';
      std::memcpy(out, d + 1, 16);  // 16 fixed bytes, of which significant - 1 count
      out += significant - 1;
    }
    *out++ = 'e';
    *out++ = '-';
    *out++ = static_cast<char>('0' + (-x) / 10);
    *out++ = static_cast<char>('0' + (-x) % 10);
    return out;
  }
  if (x >= 0) {
    std::memcpy(out, d, 16);
    out += x + 1;
    if (significant > x + 1) {
      *out++ = '.';
      std::memcpy(out, d + x + 1, 16);
      out += significant - x - 1;
    }
    return out;
  }
  *out++ = '0';
  *out++ = '.';
  std::memcpy(out, "0000", 4);  // the -x - 1 <= 3 zeros after the point
  out += -x - 1;
  std::memcpy(out, d, 16);
  return out + significant;
}

}  // namespace obs_track::io
