// Floating-point expansion arithmetic (Priest, Shewchuk): a number is an unevaluated sum of
// doubles ordered by increasing magnitude, each pair strongly nonoverlapping. Sums and products
// are exact as long as no product underflows or overflows; the caller checks the input range.
//
// Expansion is a value type with a fixed inline capacity, so that one formula template serves
// both this type and GMP integers. An operation whose result could exceed the capacity throws
// ExpansionCapacity; the predicates then fall back to GMP.
//
// Requires IEEE round-to-nearest-even double arithmetic without contraction (built with
// -ffp-contract=off); the two-product uses a fused multiply-add only where the hardware has one.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tetfront::detail {

struct ExpansionCapacity : std::exception {
  const char* what() const noexcept override { return "expansion capacity exceeded"; }
};

inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  y = (a - av) + (bv - b);
}

inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
#if defined(__FMA__)
  y = std::fma(a, b, -x);
#else
  // Dekker's product with Veltkamp's split at 2^27 + 1.
  constexpr double splitter = 134217729.0;
  double c = splitter * a;
  const double ahi = c - (c - a), alo = a - ahi;
  c = splitter * b;
  const double bhi = c - (c - b), blo = b - bhi;
  const double err1 = x - ahi * bhi;
  const double err2 = err1 - alo * bhi;
  const double err3 = err2 - ahi * blo;
  y = alo * blo - err3;
#endif
}

class Expansion {
 public:
  static constexpr int kCapacity = 384;

  Expansion() = default;
  // Copies move only the used components, not the whole inline buffer.
  Expansion(const Expansion& o) : n_(o.n_) { std::copy(o.v_, o.v_ + o.n_, v_); }
  Expansion& operator=(const Expansion& o) {
    n_ = o.n_;
    std::copy(o.v_, o.v_ + o.n_, v_);
    return *this;
  }
  explicit Expansion(double a) {
    if (a != 0) v_[n_++] = a;
  }
  /// The exact difference a - b.
  static Expansion diff(double a, double b) {
    Expansion r;
    double x, y;
    two_diff(a, b, x, y);
    if (y != 0) r.v_[r.n_++] = y;
    if (x != 0) r.v_[r.n_++] = x;
    return r;
  }

  int size() const { return n_; }
  int sign() const { return n_ == 0 ? 0 : (v_[n_ - 1] > 0 ? 1 : -1); }
  /// The sum of the components rounded step by step: an approximation of the value.
  double estimate() const {
    double s = 0;
    for (int i = 0; i < n_; ++i) s += v_[i];
    return s;
  }

  friend Expansion operator-(const Expansion& e) {
    Expansion r;
    r.n_ = e.n_;
    for (int i = 0; i < e.n_; ++i) r.v_[i] = -e.v_[i];
    return r;
  }

  // Shewchuk's fast_expansion_sum_zeroelim.
  friend Expansion operator+(const Expansion& e, const Expansion& f) {
    if (e.n_ == 0) return f;
    if (f.n_ == 0) return e;
    if (e.n_ + f.n_ > kCapacity) throw ExpansionCapacity{};
    Expansion h;
    const double* ev = e.v_;
    const double* fv = f.v_;
    const int elen = e.n_, flen = f.n_;
    int ei = 0, fi = 0;
    double q, qnew, hh;
    double enow = ev[0], fnow = fv[0];
    if ((fnow > enow) == (fnow > -enow)) {
      q = enow;
      enow = ++ei < elen ? ev[ei] : 0;
    } else {
      q = fnow;
      fnow = ++fi < flen ? fv[fi] : 0;
    }
    if (ei < elen && fi < flen) {
      if ((fnow > enow) == (fnow > -enow)) {
        fast_two_sum(enow, q, qnew, hh);
        enow = ++ei < elen ? ev[ei] : 0;
      } else {
        fast_two_sum(fnow, q, qnew, hh);
        fnow = ++fi < flen ? fv[fi] : 0;
      }
      q = qnew;
      if (hh != 0) h.v_[h.n_++] = hh;
      while (ei < elen && fi < flen) {
        if ((fnow > enow) == (fnow > -enow)) {
          two_sum(q, enow, qnew, hh);
          enow = ++ei < elen ? ev[ei] : 0;
        } else {
          two_sum(q, fnow, qnew, hh);
          fnow = ++fi < flen ? fv[fi] : 0;
        }
        q = qnew;
        if (hh != 0) h.v_[h.n_++] = hh;
      }
    }
    while (ei < elen) {
      two_sum(q, enow, qnew, hh);
      enow = ++ei < elen ? ev[ei] : 0;
      q = qnew;
      if (hh != 0) h.v_[h.n_++] = hh;
    }
    while (fi < flen) {
      two_sum(q, fnow, qnew, hh);
      fnow = ++fi < flen ? fv[fi] : 0;
      q = qnew;
      if (hh != 0) h.v_[h.n_++] = hh;
    }
    if (q != 0 || h.n_ == 0) h.v_[h.n_++] = q;
    if (h.n_ == 1 && h.v_[0] == 0) h.n_ = 0;
    return h;
  }

  friend Expansion operator-(const Expansion& e, const Expansion& f) { return e + (-f); }

  friend Expansion operator*(const Expansion& e, const Expansion& f) {
    if (e.n_ == 0 || f.n_ == 0) return Expansion{};
    if (2 * e.n_ * f.n_ > kCapacity) throw ExpansionCapacity{};
    // Multiply the longer by each component of the shorter, summing the partial products.
    const Expansion& big = e.n_ >= f.n_ ? e : f;
    const Expansion& small = e.n_ >= f.n_ ? f : e;
    Expansion acc = big.scaled(small.v_[0]);
    for (int i = 1; i < small.n_; ++i) acc = acc + big.scaled(small.v_[i]);
    return acc.compressed();
  }

 private:
  static void fast_two_sum(double a, double b, double& x, double& y) {
    x = a + b;
    y = b - (x - a);
  }

  // Shewchuk's scale_expansion_zeroelim: this * b.
  Expansion scaled(double b) const {
    Expansion h;
    double q, sum, hh, p1, p0;
    two_product(v_[0], b, q, hh);
    if (hh != 0) h.v_[h.n_++] = hh;
    for (int i = 1; i < n_; ++i) {
      two_product(v_[i], b, p1, p0);
      two_sum(q, p0, sum, hh);
      if (hh != 0) h.v_[h.n_++] = hh;
      fast_two_sum(p1, sum, q, hh);
      if (hh != 0) h.v_[h.n_++] = hh;
    }
    if (q != 0) h.v_[h.n_++] = q;
    return h;
  }

  // Shewchuk's compress: the same value in a nonadjacent expansion, usually much shorter.
  Expansion compressed() const {
    if (n_ <= 1) return *this;
    Expansion h;
    double g[kCapacity];
    int bottom = n_ - 1;
    double q = v_[bottom];
    for (int i = n_ - 2; i >= 0; --i) {
      double qnew, qq;
      fast_two_sum(q, v_[i], qnew, qq);
      if (qq != 0) {
        g[bottom--] = qnew;
        q = qq;
      } else {
        q = qnew;
      }
    }
    int top = 0;
    for (int i = bottom + 1; i < n_; ++i) {
      double qnew, qq;
      fast_two_sum(g[i], q, qnew, qq);
      if (qq != 0) g[top++] = qq;
      q = qnew;
    }
    g[top++] = q;
    for (int i = 0; i < top; ++i)
      if (g[i] != 0) h.v_[h.n_++] = g[i];
    return h;
  }

  double v_[kCapacity];
  int n_ = 0;
};

}  // namespace tetfront::detail
