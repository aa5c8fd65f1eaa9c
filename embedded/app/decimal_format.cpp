#include "decimal_format.hpp"

#include <cstdint>
#include <cstring>

namespace homotopath::fw {

namespace {

constexpr std::uint32_t kBase = 1000000000u;  // nine decimal digits per limb
// The longest exact expansion is the smallest subnormal's: 2^53 * 5^1074 has 767 digits.
constexpr int kMaxLimbs = 90;

// A non-negative integer in base 1e9, least significant limb first.
class BigDecimal {
 public:
  explicit BigDecimal(std::uint64_t v) {
    while (v != 0) {
      limb_[size_++] = static_cast<std::uint32_t>(v % kBase);
      v /= kBase;
    }
  }

  // limb < 1e9 and factor < 2^32: limb * factor + carry stays below 2^64.
  void multiply(std::uint32_t factor) {
    std::uint64_t carry = 0;
    for (int i = 0; i < size_; ++i) {
      const std::uint64_t p = std::uint64_t(limb_[i]) * factor + carry;
      limb_[i] = static_cast<std::uint32_t>(p % kBase);
      carry = p / kBase;
    }
    while (carry != 0) {
      limb_[size_++] = static_cast<std::uint32_t>(carry % kBase);
      carry /= kBase;
    }
  }

  int digit_count() const { return top_digits() + 9 * (size_ - 1); }

  // Decimal digit k, counted from the most significant (k = 0).
  int digit(int k) const {
    const int top = top_digits();
    std::uint32_t v;
    int from_right;
    if (k < top) {
      v = limb_[size_ - 1];
      from_right = top - 1 - k;
    } else {
      const int j = k - top;
      v = limb_[size_ - 2 - j / 9];
      from_right = 8 - j % 9;
    }
    while (from_right-- > 0) v /= 10;
    return static_cast<int>(v % 10);
  }

  bool any_nonzero_from(int k) const {
    for (int i = k; i < digit_count(); ++i)
      if (digit(i) != 0) return true;
    return false;
  }

 private:
  int top_digits() const {
    int n = 1;
    for (std::uint32_t v = limb_[size_ - 1]; v >= 10; v /= 10) ++n;
    return n;
  }

  std::uint32_t limb_[kMaxLimbs] = {};
  int size_ = 0;
};

char* copy(char* p, const char* s) {
  while (*s != '\0') *p++ = *s++;
  return p;
}

}  // namespace

std::size_t format_g(double value, int precision, char* out) {
  constexpr int kMaxPrecision = 40;
  precision = precision < 1 ? 1 : (precision > kMaxPrecision ? kMaxPrecision : precision);
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const int exponent_bits = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t mantissa = bits & ((std::uint64_t(1) << 52) - 1);
  char* p = out;
  if (bits >> 63) *p++ = '-';
  if (exponent_bits == 0x7ff) {
    p = copy(p, mantissa != 0 ? "nan" : "inf");
    *p = '\0';
    return static_cast<std::size_t>(p - out);
  }
  if (exponent_bits == 0 && mantissa == 0) {
    *p++ = '0';
    *p = '\0';
    return static_cast<std::size_t>(p - out);
  }

  // value = mantissa * 2^e2 exactly; as a decimal, digits(n) * 10^e10.
  int e2 = -1074;
  if (exponent_bits != 0) {
    mantissa |= std::uint64_t(1) << 52;
    e2 = exponent_bits - 1075;
  }
  BigDecimal n(mantissa);
  int e10 = 0;
  if (e2 > 0) {
    for (int left = e2; left > 0; left -= 31)
      n.multiply(std::uint32_t(1) << (left < 31 ? left : 31));
  } else if (e2 < 0) {
    // 2^-k = 5^k / 10^k; 5^13 is the largest power of 5 below 2^32.
    for (int left = -e2; left > 0; left -= 13) {
      std::uint32_t f = 1;
      for (int i = 0; i < (left < 13 ? left : 13); ++i) f *= 5;
      n.multiply(f);
    }
    e10 = e2;
  }

  const int count = n.digit_count();
  int x = count - 1 + e10;  // decimal exponent of the leading digit
  int d[kMaxPrecision];
  for (int i = 0; i < precision; ++i) d[i] = i < count ? n.digit(i) : 0;
  if (precision < count) {  // round half to even, as glibc does in the default rounding mode
    const int next = n.digit(precision);
    if (next > 5 || (next == 5 && (n.any_nonzero_from(precision + 1) || d[precision - 1] % 2))) {
      int i = precision - 1;
      while (i >= 0 && d[i] == 9) d[i--] = 0;
      if (i < 0) {
        d[0] = 1;
        ++x;
      } else {
        ++d[i];
      }
    }
  }
  int len = precision;  // %g drops trailing zeros
  while (len > 1 && d[len - 1] == 0) --len;

  if (x < -4 || x >= precision) {
    *p++ = static_cast<char>('0' + d[0]);
    if (len > 1) *p++ = '.';
    for (int i = 1; i < len; ++i) *p++ = static_cast<char>('0' + d[i]);
    *p++ = 'e';
    *p++ = x < 0 ? '-' : '+';
    const int ax = x < 0 ? -x : x;
    if (ax >= 100) *p++ = static_cast<char>('0' + ax / 100);
    *p++ = static_cast<char>('0' + ax / 10 % 10);
    *p++ = static_cast<char>('0' + ax % 10);
  } else if (x >= 0) {
    for (int i = 0; i <= x; ++i) *p++ = static_cast<char>('0' + d[i]);
    if (len > x + 1) *p++ = '.';
    for (int i = x + 1; i < len; ++i) *p++ = static_cast<char>('0' + d[i]);
  } else {
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -x - 1; ++i) *p++ = '0';
    for (int i = 0; i < len; ++i) *p++ = static_cast<char>('0' + d[i]);
  }
  *p = '\0';
  return static_cast<std::size_t>(p - out);
}

}  // namespace homotopath::fw
