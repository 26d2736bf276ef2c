// WriteShortest (log/shortest_double.h) writes exactly the bytes of
// std::to_chars(first, last, double), the form log.csv has always had: on
// random bit patterns (every exponent, both signs, NaN payloads), on numbers
// of a few decimal digits at every scale (the fixed / scientific choice and
// its ties), on powers of two and ten and their neighbours (the uneven
// rounding interval at a power of two, ties to even), on whole numbers and
// on zero, subnormals and the infinities.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "log/shortest_double.h"

namespace kubir {
namespace {

constexpr int kRandomBits = 300000;     // random bit patterns
constexpr int kRandomScaled = 200000;   // uniform mantissas times 10^[-20, 20)
constexpr int kShortDecimals = 200000;  // up to 7 digits, 10^0 to 10^-11
constexpr std::uint64_t kSeed = 27;

class Checker {
 public:
  void Check(double v) {
    char want[64], got[64];
    char* const want_end = std::to_chars(want, want + sizeof want, v).ptr;
    char* const got_end = WriteShortest(got, v);
    ++count_;
    const std::string a(want, want_end), b(got, got_end);
    if (a != b && ++bad_ <= kShown) {
      ADD_FAILURE() << "bits " << Bits(v) << ": std::to_chars '" << a
                    << "', WriteShortest '" << b << "'";
    }
  }
  int count() const { return count_; }
  int bad() const { return bad_; }

 private:
  static constexpr int kShown = 20;  // failures reported one by one
  static std::uint64_t Bits(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  int count_ = 0, bad_ = 0;
};

TEST(ShortestDouble, IsByteForByteStdToChars) {
  Checker c;
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < kRandomBits; ++i) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    c.Check(v);
  }
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int i = 0; i < kRandomScaled; ++i) {
    const int e = static_cast<int>(rng() % 40) - 20;
    c.Check(unit(rng) * std::pow(10.0, e));
  }
  for (int i = 0; i < kShortDecimals; ++i) {
    const double digits = static_cast<double>(rng() % 20000001) - 1e7;
    c.Check(digits / std::pow(10.0, static_cast<int>(rng() % 12)));
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (int e = -325; e <= 308; ++e) {
    for (int m = 1; m <= 99; m += 7) {
      const double v = m * std::pow(10.0, e);
      c.Check(v);
      c.Check(std::nextafter(v, 0.0));
      c.Check(std::nextafter(v, inf));
    }
  }
  for (int e = -1074; e <= 1023; ++e) {
    const double v = std::ldexp(1.0, e);
    c.Check(v);
    c.Check(-v);
    c.Check(std::nextafter(v, 0.0));
    c.Check(std::nextafter(v, inf));
  }
  for (double v = 1; v < 1e22; v *= 3) c.Check(std::round(v));
  for (const double v :
       {0.0, -0.0, inf, -inf, std::numeric_limits<double>::quiet_NaN(),
        -std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::denorm_min(),
        std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
        0.1, 1e-4, 1.2e-4, 1e5, 1.5e5, 9007199254740993.0}) {
    c.Check(v);
  }
  EXPECT_EQ(c.bad(), 0) << "of " << c.count();
  std::printf("%d doubles, %d differ\n", c.count(), c.bad());
}

}  // namespace
}  // namespace kubir
