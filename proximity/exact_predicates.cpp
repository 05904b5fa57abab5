#include "proximity/exact_predicates.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace attache::proximity {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon() / 2;  // unit roundoff
/// Forward error bounds of the plain evaluations below, relative to their permanents; twice
/// Shewchuk's (7 eps and 3 eps, plus higher-order terms) so that a compiler's fused
/// multiply-adds cannot make them too tight.
constexpr double kOrient3dBound = 16 * kEps;
constexpr double kOrient2dBound = 8 * kEps;
/// Longest expansion the exact orient3d builds: 3 terms x (2 x (2 x 2 x 2 x 2)) components.
constexpr int kMaxExpansion = 192;

/// A nonoverlapping expansion: the exact sum of c[0..n), increasing in magnitude. Only the
/// first n components are ever read or copied.
struct Expansion {
  double c[kMaxExpansion];
  int n = 0;
  Expansion() = default;
  Expansion(const Expansion& o) : n(o.n) { std::copy(o.c, o.c + o.n, c); }
  Expansion& operator=(const Expansion& o) {
    n = o.n;
    std::copy(o.c, o.c + o.n, c);
    return *this;
  }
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
  y = std::fma(a, b, -x);
}

/// h = e + b, b a double (Shewchuk's grow-expansion; zero components dropped). h may not be e.
int grow(const double* e, int n, double b, double* h) {
  int k = 0;
  double q = b;
  for (int i = 0; i < n; ++i) {
    double sum, err;
    two_sum(q, e[i], sum, err);
    q = sum;
    if (err != 0) h[k++] = err;
  }
  if (q != 0) h[k++] = q;
  return k;
}

/// h = e + f (Shewchuk's expansion sum: f's components grown in one by one, ping-ponging
/// between h and a scratch buffer).
void add(const Expansion& e, const Expansion& f, Expansion& h) {
  if (f.n == 0) {
    if (&h != &e) h = e;
    return;
  }
  double buffer[2][kMaxExpansion];
  const double* src = e.c;
  int n = e.n;
  for (int j = 0; j < f.n; ++j) {
    double* dst = buffer[j & 1];
    n = grow(src, n, f.c[j], dst);
    src = dst;
  }
  std::copy(src, src + n, h.c);
  h.n = n;
}
/// h = e * b (Shewchuk's scale-expansion; zero components dropped).
void scale(const Expansion& e, double b, Expansion& h) {
  h.n = 0;
  if (e.n == 0) return;
  double q, low;
  two_product(e.c[0], b, q, low);
  if (low != 0) h.c[h.n++] = low;
  for (int i = 1; i < e.n; ++i) {
    double hi, lo, sum, err;
    two_product(e.c[i], b, hi, lo);
    two_sum(q, lo, sum, err);
    if (err != 0) h.c[h.n++] = err;
    two_sum(hi, sum, q, err);
    if (err != 0) h.c[h.n++] = err;
  }
  if (q != 0) h.c[h.n++] = q;
}

void multiply(const Expansion& e, const Expansion& f, Expansion& h) {
  h.n = 0;
  for (int j = 0; j < f.n; ++j) {
    Expansion t;
    scale(e, f.c[j], t);
    add(h, t, h);
  }
}

void negate(Expansion& e) {
  for (int i = 0; i < e.n; ++i) e.c[i] = -e.c[i];
}

Expansion difference(double a, double b) {
  Expansion e;
  double x, y;
  two_diff(a, b, x, y);
  if (y != 0) e.c[e.n++] = y;
  if (x != 0) e.c[e.n++] = x;
  return e;
}

int sign(const Expansion& e) {
  // The largest component decides: the others sum to less than half an ulp of it.
  for (int i = e.n - 1; i >= 0; --i)
    if (e.c[i] != 0) return e.c[i] > 0 ? 1 : -1;
  return 0;
}

/// x0 * y1 - x1 * y0, exactly.
Expansion cross_term(const Expansion& x0, const Expansion& y1, const Expansion& x1,
                     const Expansion& y0) {
  Expansion p, q, r;
  multiply(x0, y1, p);
  multiply(x1, y0, q);
  negate(q);
  add(p, q, r);
  return r;
}

int orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  Expansion u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = difference(b[k], a[k]);
    v[k] = difference(c[k], a[k]);
    w[k] = difference(p[k], a[k]);
  }
  // (u x v) . w
  Expansion total;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const Expansion n_k = cross_term(u[i], v[j], u[j], v[i]);
    Expansion term;
    multiply(n_k, w[k], term);
    add(total, term, total);
  }
  return sign(total);
}

}  // namespace

double orient3d_value(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  return (b - a).cross(c - a).dot(p - a);
}

int orient3d_sign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  const Vec3 u = b - a, v = c - a, w = p - a;
  const double n0 = u.y() * v.z() - u.z() * v.y();
  const double n1 = u.z() * v.x() - u.x() * v.z();
  const double n2 = u.x() * v.y() - u.y() * v.x();
  const double det = n0 * w.x() + n1 * w.y() + n2 * w.z();
  const double permanent = (std::abs(u.y() * v.z()) + std::abs(u.z() * v.y())) * std::abs(w.x()) +
                           (std::abs(u.z() * v.x()) + std::abs(u.x() * v.z())) * std::abs(w.y()) +
                           (std::abs(u.x() * v.y()) + std::abs(u.y() * v.x())) * std::abs(w.z());
  const double bound = kOrient3dBound * permanent;
  // The bound covers the rounding of the differences too (they are the first operation).
  if (det > bound) return 1;
  if (det < -bound) return -1;
  // A zero permanent means every term has an exactly zero factor (a difference is zero only
  // for equal coordinates, a product only for a zero factor, without underflow): coplanar in
  // an axis plane, as mesh caps and box faces are. Exactly zero, no expansion needed.
  if (permanent == 0) return 0;
  return orient3d_exact(a, b, c, p);
}

int orient2d_sign(const Vec3& a, const Vec3& b, const Vec3& c, int i, int j) {
  const double ux = b[i] - a[i], uy = b[j] - a[j], vx = c[i] - a[i], vy = c[j] - a[j];
  const double l = ux * vy, r = uy * vx;
  const double det = l - r;
  const double bound = kOrient2dBound * (std::abs(l) + std::abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  if (l == 0 && r == 0) return 0;  // both products have a zero factor (see orient3d_sign)
  const Expansion e = cross_term(difference(b[i], a[i]), difference(c[j], a[j]),
                                 difference(b[j], a[j]), difference(c[i], a[i]));
  return sign(e);
}

}  // namespace attache::proximity
