// Doubles as GMP integers times one common power of two, for the exact GMP layer.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include <gmpxx.h>

namespace tetfront::detail {

/// The smallest ulp exponent E of the nonzero values (each value is a multiple of 2^E);
/// 0 if all are zero.
template <std::size_t N>
int common_exponent(const std::array<double, N>& c) {
  int emin = 0;
  bool any = false;
  for (double x : c) {
    if (x == 0) continue;
    int e;
    std::frexp(x, &e);
    emin = any ? std::min(emin, e - 53) : e - 53;
    any = true;
  }
  return emin;
}

/// The values as exact integers z_i with c_i = z_i * 2^E, E = common_exponent(c).
template <std::size_t N>
std::array<mpz_class, N> to_integers(const std::array<double, N>& c) {
  const int emin = common_exponent(c);
  std::array<mpz_class, N> out;
  for (std::size_t i = 0; i < N; ++i) {
    if (c[i] == 0) continue;  // mpz_class starts at 0
    int e;
    const double m = std::frexp(c[i], &e);
    out[i] = mpz_class(std::ldexp(m, 53));
    mpz_mul_2exp(out[i].get_mpz_t(), out[i].get_mpz_t(), static_cast<mp_bitcnt_t>(e - 53 - emin));
  }
  return out;
}

}  // namespace tetfront::detail
