#include "log/shortest_double.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <vector>

namespace kubir {

namespace {

using u64 = std::uint64_t;
__extension__ typedef unsigned __int128 u128;  // a GCC and Clang type

constexpr int kMantissaBits = 52;
constexpr int kExponentBias = 1023;
// bits kept of 5^q and of 2^k / 5^q in the tables (Ryu's 125: exact enough
// for every double, Adams 2018 sec. 3)
constexpr int kPow5Bits = 125;
constexpr int kPow5InvBits = 125;
// table sizes: the largest q of a normal double's decimal exponent (291) and
// the largest 5-power of its negative binary exponents (325)
constexpr int kInvTableSize = 342;
constexpr int kTableSize = 326;

// ceil(log2(5^e)) for e >= 1, and 1 for e = 0 (0 <= e <= 3528)
int Pow5Bits(int e) {
  return static_cast<int>((static_cast<std::uint32_t>(e) * 1217359) >> 19) + 1;
}
// floor(log10(2^e)), floor(log10(5^e)) for 0 <= e <= 1650, 2620
int Log10Pow2(int e) {
  return static_cast<int>((static_cast<std::uint32_t>(e) * 78913) >> 18);
}
int Log10Pow5(int e) {
  return static_cast<int>((static_cast<std::uint32_t>(e) * 732923) >> 20);
}

// an unsigned big integer, 32-bit limbs, least significant first: only what
// building the tables needs
struct Big {
  std::vector<std::uint32_t> limb;

  int Bits() const {
    for (int i = static_cast<int>(limb.size()) - 1; i >= 0; --i) {
      if (limb[i]) return 32 * i + 32 - __builtin_clz(limb[i]);
    }
    return 0;
  }
  void MulSmall(std::uint32_t f) {
    u64 carry = 0;
    for (std::uint32_t& l : limb) {
      const u64 x = static_cast<u64>(l) * f + carry;
      l = static_cast<std::uint32_t>(x);
      carry = x >> 32;
    }
    if (carry) limb.push_back(static_cast<std::uint32_t>(carry));
  }
  void Double() { MulSmall(2); }
  bool AtLeast(const Big& b) const {
    const size_t n = std::max(limb.size(), b.limb.size());
    for (size_t i = n; i-- > 0;) {
      const std::uint32_t x = i < limb.size() ? limb[i] : 0;
      const std::uint32_t y = i < b.limb.size() ? b.limb[i] : 0;
      if (x != y) return x > y;
    }
    return true;
  }
  void Subtract(const Big& b) {  // *this >= b
    std::int64_t borrow = 0;
    for (size_t i = 0; i < limb.size(); ++i) {
      std::int64_t x = static_cast<std::int64_t>(limb[i]) - borrow -
                       (i < b.limb.size() ? b.limb[i] : 0);
      borrow = x < 0;
      if (x < 0) x += std::int64_t{1} << 32;
      limb[i] = static_cast<std::uint32_t>(x);
    }
  }
  // bits [s, s + 128) of the number (s may be negative: a left shift)
  u128 Window(int s) const {
    u128 r = 0;
    for (int b = 127; b >= 0; --b) {
      const int at = s + b;
      r <<= 1;
      if (at >= 0 && at / 32 < static_cast<int>(limb.size()))
        r |= (limb[at / 32] >> (at % 32)) & 1;
    }
    return r;
  }
};

struct Tables {
  u64 pow5[kTableSize][2];         // 5^i >> (bits(5^i) - 125), low, high
  u64 pow5_inv[kInvTableSize][2];  // floor(2^(bits(5^i) - 1 + 125) / 5^i) + 1
};

void Store(u128 x, u64 out[2]) {
  out[0] = static_cast<u64>(x);
  out[1] = static_cast<u64>(x >> 64);
}

Tables MakeTables() {
  Tables t;
  Big p{{1}};  // 5^i
  for (int i = 0; i < kInvTableSize; ++i) {
    const int len = p.Bits();
    if (i < kTableSize) Store(p.Window(len - kPow5Bits), t.pow5[i]);
    // long division of 2^(len - 1 + 125) by 5^i: the dividend's leading len
    // bits are 2^(len - 1), then 125 zero bits follow
    Big r;
    r.limb.assign((len - 1) / 32 + 1, 0);
    r.limb.back() = std::uint32_t{1} << ((len - 1) % 32);
    u128 q = 0;
    for (int bit = kPow5InvBits; bit >= 0; --bit) {
      if (bit < kPow5InvBits) r.Double();
      if (r.AtLeast(p)) {
        r.Subtract(p);
        q |= u128{1} << bit;
      }
    }
    Store(q + 1, t.pow5_inv[i]);
    p.MulSmall(5);
  }
  return t;
}

const Tables& GetTables() {
  static const Tables tables = MakeTables();
  return tables;
}

int Pow5Factor(u64 v) {
  int n = 0;
  while (v % 5 == 0) {
    v /= 5;
    ++n;
  }
  return n;
}
bool MultipleOfPow5(u64 v, int p) { return Pow5Factor(v) >= p; }
bool MultipleOfPow2(u64 v, int p) { return (v & ((u64{1} << p) - 1)) == 0; }

// (m * mul) >> j for a 128-bit mul, j >= 64
u64 MulShift(u64 m, const u64* mul, int j) {
  const u128 b0 = static_cast<u128>(m) * mul[0];
  const u128 b2 = static_cast<u128>(m) * mul[1];
  return static_cast<u64>(((b0 >> 64) + b2) >> (j - 64));
}

// digits of v < 10^17, the longest first: a log's numbers have 15-17
int DecimalLength(u64 v) {
  u64 p = 10000000000000000;  // 10^16
  for (int n = 17; n > 1; --n, p /= 10) {
    if (v >= p) return n;
  }
  return 1;
}

struct Decimal {
  u64 mantissa;  // the shortest digits
  int exponent;  // value = mantissa * 10^exponent
};

// Ryu's shortest decimal of a normal double (Adams 2018, d2d)
Decimal Shortest(u64 ieee_mantissa, int ieee_exponent) {
  const Tables& tab = GetTables();
  const int e2 = ieee_exponent - kExponentBias - kMantissaBits - 2;
  const u64 m2 = (u64{1} << kMantissaBits) | ieee_mantissa;
  const bool accept_bounds = (m2 & 1) == 0;  // round-half-even reading
  const u64 mv = 4 * m2;
  // the lower neighbour is half as far at a power of two
  const int mm_shift = ieee_mantissa != 0 || ieee_exponent <= 1;
  u64 vr, vp, vm;
  int e10;
  bool vm_trailing_zeros = false, vr_trailing_zeros = false;
  if (e2 >= 0) {
    const int q = Log10Pow2(e2) - (e2 > 3);
    e10 = q;
    const int k = kPow5InvBits + Pow5Bits(q) - 1;
    const int i = -e2 + q + k;
    const u64* mul = tab.pow5_inv[q];
    vr = MulShift(4 * m2, mul, i);
    vp = MulShift(4 * m2 + 2, mul, i);
    vm = MulShift(4 * m2 - 1 - mm_shift, mul, i);
    if (q <= 21) {
      if (mv % 5 == 0) {
        vr_trailing_zeros = MultipleOfPow5(mv, q);
      } else if (accept_bounds) {
        vm_trailing_zeros = MultipleOfPow5(mv - 1 - mm_shift, q);
      } else {
        vp -= MultipleOfPow5(mv + 2, q);
      }
    }
  } else {
    const int q = Log10Pow5(-e2) - (-e2 > 1);
    e10 = q + e2;
    const int i = -e2 - q;
    const int k = Pow5Bits(i) - kPow5Bits;
    const int j = q - k;
    const u64* mul = tab.pow5[i];
    vr = MulShift(4 * m2, mul, j);
    vp = MulShift(4 * m2 + 2, mul, j);
    vm = MulShift(4 * m2 - 1 - mm_shift, mul, j);
    if (q <= 1) {
      vr_trailing_zeros = true;
      if (accept_bounds) {
        vm_trailing_zeros = mm_shift == 1;
      } else {
        --vp;
      }
    } else if (q < 63) {
      vr_trailing_zeros = MultipleOfPow2(mv, q);
    }
  }
  // drop digits while the interval still holds a shorter number
  int removed = 0;
  int last_removed = 0;
  // one digit off vr, vp and vm; last_removed: vr's
  const auto drop = [&] {
    vr_trailing_zeros &= last_removed == 0;
    last_removed = static_cast<int>(vr % 10);
    vr /= 10;
    vp /= 10;
    vm /= 10;
    ++removed;
  };
  u64 output;
  if (vm_trailing_zeros || vr_trailing_zeros) {
    while (vp / 10 > vm / 10) {
      vm_trailing_zeros &= vm % 10 == 0;
      drop();
    }
    if (vm_trailing_zeros) {
      while (vm % 10 == 0) drop();
    }
    // exactly halfway: round to even
    if (vr_trailing_zeros && last_removed == 5 && vr % 2 == 0) last_removed = 4;
    output = vr + ((vr == vm && (!accept_bounds || !vm_trailing_zeros)) ||
                   last_removed >= 5);
  } else {
    // the common case: two digits at once first; the rounding looks at the
    // last digit removed (the most significant of them)
    if (vp / 100 > vm / 100) {
      last_removed = static_cast<int>(vr % 100) / 10;
      vr /= 100;
      vp /= 100;
      vm /= 100;
      removed += 2;
    }
    while (vp / 10 > vm / 10) drop();
    output = vr + (vr == vm || last_removed >= 5);
  }
  return {output, e10 + removed};
}

// "00" "01" ... "99"
struct DigitPairs {
  std::array<char, 200> c{};
  constexpr DigitPairs() {
    for (int i = 0; i < 100; ++i) {
      c[2 * i] = static_cast<char>('0' + i / 10);
      c[2 * i + 1] = static_cast<char>('0' + i % 10);
    }
  }
};
constexpr DigitPairs kPairs;
const char* const kDigitPairs = kPairs.c.data();

// the n decimal digits of v at p (v < 10^n, n <= 17): eight digits by one
// 64-bit division, then four at a time in 32 bits
void PutDigits(char* p, u64 v, int n) {
  char* e = p + n;
  if (v >> 32) {
    const u64 q = v / 100000000;
    std::uint32_t r = static_cast<std::uint32_t>(v - q * 100000000);
    v = q;  // < 10^9 < 2^32
    const std::uint32_t lo = r % 10000;
    r /= 10000;
    std::memcpy(e - 2, kDigitPairs + 2 * (lo % 100), 2);
    std::memcpy(e - 4, kDigitPairs + 2 * (lo / 100), 2);
    std::memcpy(e - 6, kDigitPairs + 2 * (r % 100), 2);
    std::memcpy(e - 8, kDigitPairs + 2 * (r / 100), 2);
    e -= 8;
  }
  std::uint32_t w = static_cast<std::uint32_t>(v);
  while (w >= 10000) {
    const std::uint32_t c = w % 10000;
    w /= 10000;
    std::memcpy(e - 2, kDigitPairs + 2 * (c % 100), 2);
    std::memcpy(e - 4, kDigitPairs + 2 * (c / 100), 2);
    e -= 4;
  }
  if (w >= 100) {
    std::memcpy(e - 2, kDigitPairs + 2 * (w % 100), 2);
    w /= 100;
    e -= 2;
  }
  if (w >= 10) {
    std::memcpy(e - 2, kDigitPairs + 2 * w, 2);
  } else {
    e[-1] = static_cast<char>('0' + w);
  }
}

char* Fallback(char* p, double v) {
  return std::to_chars(p, p + kShortestDoubleRoom, v).ptr;
}

}  // namespace

void PrepareShortest() { GetTables(); }

char* WriteShortest(char* p, double v) {
  u64 bits;
  std::memcpy(&bits, &v, sizeof bits);
  const bool negative = bits >> 63;
  const u64 ieee_mantissa = bits & ((u64{1} << kMantissaBits) - 1);
  const int ieee_exponent = static_cast<int>((bits >> kMantissaBits) & 0x7ff);
  // zero, subnormals, infinities, NaN
  if (ieee_exponent == 0 || ieee_exponent == 0x7ff) return Fallback(p, v);
  const Decimal dec = Shortest(ieee_mantissa, ieee_exponent);
  const int n = DecimalLength(dec.mantissa);
  const int sci_exp = dec.exponent + n - 1;
  const int abs_sci_exp = sci_exp < 0 ? -sci_exp : sci_exp;
  const int sci_len = n + (n > 1) + (abs_sci_exp >= 100 ? 5 : 4);
  const int point = n + dec.exponent;  // digits before the decimal point
  const int fixed_len = dec.exponent >= 0 ? point
                        : point > 0       ? n + 1
                                          : 2 - point + n;
  if (fixed_len <= sci_len) {
    // a whole number: libstdc++ prints the double's exact integer
    if (dec.exponent >= 0) return Fallback(p, v);
    if (negative) *p++ = '-';
    if (point > 0) {
      PutDigits(p, dec.mantissa, n);
      std::memmove(p + point + 1, p + point, n - point);
      p[point] = '.';
      return p + n + 1;
    }
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -point; ++i) *p++ = '0';
    PutDigits(p, dec.mantissa, n);
    return p + n;
  }
  if (negative) *p++ = '-';
  // d.ddde+XX: the digits one place to the right, the first moved before '.'
  PutDigits(p + 1, dec.mantissa, n);
  p[0] = p[1];
  if (n > 1) {
    p[1] = '.';
    p += n + 1;
  } else {
    p += 1;
  }
  *p++ = 'e';
  *p++ = sci_exp < 0 ? '-' : '+';
  if (abs_sci_exp >= 100) {
    *p++ = static_cast<char>('0' + abs_sci_exp / 100);
    std::memcpy(p, kDigitPairs + 2 * (abs_sci_exp % 100), 2);
  } else {
    std::memcpy(p, kDigitPairs + 2 * abs_sci_exp, 2);
  }
  return p + 2;
}

}  // namespace kubir
