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

inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  y = b - (x - a);
}

// The array forms of the two operations everything else is built from. Expansions are arrays
// of components by increasing magnitude, zeros eliminated; each returns the length it wrote.

/// Shewchuk's fast_expansion_sum_zeroelim: h = e + f (h holds elen + flen; not e or f).
inline int expansion_sum(const double* ev, int elen, const double* fv, int flen, double* h) {
  if (elen == 0) {
    std::copy(fv, fv + flen, h);
    return flen;
  }
  if (flen == 0) {
    std::copy(ev, ev + elen, h);
    return elen;
  }
  int n = 0, ei = 0, fi = 0;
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
    if (hh != 0) h[n++] = hh;
    while (ei < elen && fi < flen) {
      if ((fnow > enow) == (fnow > -enow)) {
        two_sum(q, enow, qnew, hh);
        enow = ++ei < elen ? ev[ei] : 0;
      } else {
        two_sum(q, fnow, qnew, hh);
        fnow = ++fi < flen ? fv[fi] : 0;
      }
      q = qnew;
      if (hh != 0) h[n++] = hh;
    }
  }
  while (ei < elen) {
    two_sum(q, enow, qnew, hh);
    enow = ++ei < elen ? ev[ei] : 0;
    q = qnew;
    if (hh != 0) h[n++] = hh;
  }
  while (fi < flen) {
    two_sum(q, fnow, qnew, hh);
    fnow = ++fi < flen ? fv[fi] : 0;
    q = qnew;
    if (hh != 0) h[n++] = hh;
  }
  if (q != 0 || n == 0) h[n++] = q;
  if (n == 1 && h[0] == 0) n = 0;
  return n;
}

/// Shewchuk's scale_expansion_zeroelim: h = e * b (h holds 2 elen; not e).
inline int expansion_scale(const double* ev, int elen, double b, double* h) {
  if (elen == 0 || b == 0) return 0;
  int n = 0;
  double q, sum, hh, p1, p0;
  two_product(ev[0], b, q, hh);
  if (hh != 0) h[n++] = hh;
  for (int i = 1; i < elen; ++i) {
    two_product(ev[i], b, p1, p0);
    two_sum(q, p0, sum, hh);
    if (hh != 0) h[n++] = hh;
    fast_two_sum(p1, sum, q, hh);
    if (hh != 0) h[n++] = hh;
  }
  if (q != 0 || n == 0) h[n++] = q;
  if (n == 1 && h[0] == 0) n = 0;
  return n;
}

/// Shewchuk's compress, in place: the same value as a nonadjacent expansion, usually much
/// shorter. Returns the new length; no zero components.
inline int expansion_compress(double* h, int n) {
  if (n <= 1) return n;
  int bottom = n - 1;
  double q = h[bottom];
  for (int i = n - 2; i >= 0; --i) {
    double qnew, qq;
    fast_two_sum(q, h[i], qnew, qq);
    if (qq != 0) {
      h[bottom--] = qnew;
      q = qq;
    } else {
      q = qnew;
    }
  }
  int top = 0;
  for (int i = bottom + 1; i < n; ++i) {
    double qnew, qq;
    fast_two_sum(h[i], q, qnew, qq);
    if (qq != 0) h[top++] = qq;
    q = qnew;
  }
  if (q != 0) h[top++] = q;
  return top;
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

  friend Expansion operator+(const Expansion& e, const Expansion& f) {
    if (e.n_ + f.n_ > kCapacity) throw ExpansionCapacity{};
    Expansion h;
    h.n_ = expansion_sum(e.v_, e.n_, f.v_, f.n_, h.v_);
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
  Expansion scaled(double b) const {
    Expansion h;
    h.n_ = expansion_scale(v_, n_, b, h.v_);
    return h;
  }

  Expansion compressed() const {
    Expansion h = *this;
    h.n_ = expansion_compress(h.v_, h.n_);
    return h;
  }

  double v_[kCapacity];
  int n_ = 0;
};

}  // namespace tetfront::detail
