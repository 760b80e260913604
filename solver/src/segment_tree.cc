// Barnes–Hut tree code over straight vortex segments (docs/wake-core.md "Tree code"). The far
// field of a cell is the Taylor expansion of seed eq. 2.3's integral form,
//   v(x) = 1/(4π) Σ Γ ∫ dl × (x − y)/|x − y|³,
// about the cell centre c, with r = x − c, y = c + s and G(r) = r/|r|³:
//   G(r − s) = G − s_l ∂_l G + ½ s_l s_m ∂_l∂_m G − …,
// so that v = 1/(4π) ε_ijk [M_j G_k − D_jl ∂_l G_k + ½ Q_jlm ∂_l∂_m G_k] with the moments
//   M_j = Σ Γ ∫ dl_j,  D_jl = Σ Γ ∫ dl_j s_l,  Q_jlm = Σ Γ ∫ dl_j s_l s_m.
// For a straight segment (midpoint m, vector l, s = m + t l, t ∈ [−½, ½]): M = Γ l,
// D_jl = Γ l_j m_l, Q_jlm = Γ l_j (m_l m_m + l_l l_m / 12), and at third order
// O_jlmn = Σ Γ ∫ dl_j s_l s_m s_n = Γ l_j (m_l m_m m_n + (l_l l_m m_n + l_l m_m l_n + m_l l_m
// l_n)/12) with the term −(1/6) ε_ijk O_jlmn ∂_l∂_m∂_n G_k.
// Cores: the Scully segment formula (seed eq. 2.75, σ = r_c²) is exactly the Rosenhead–Moore
// integral with G(r) = r/(|r|² + r_c²)^(3/2), whose derivatives are those of r/|r|³ with |r|²
// → |r|² + r_c² in the powers of 1/|r| only; so its far field is the same expansion with that
// replacement (δ² = the cell's mean r_c²). The other cores depend on the distance to each
// segment's line, not to a point: their cells are far only ≥ κ core radii clear of the targets
// (SegmentTreeOptions::core_clearance; Vatistas: 1 − K ≈ (r_c/h)⁴/2 ≤ 8e-4 at h = 5 r_c, which
// kept the RMS error ≤ 4e-5 on the wakes of docs/PERFORMANCE.md "Tree code").
// Error bound (SegmentTreeOptions::tolerance; after Salmon & Warren 1994, with the kernel's
// gradient): G = −∇_r φ with φ(r − s) = 1/|r − s| = Σ_n |s|^n P_n(cos γ)/|r|^(n+1) (|P_n| ≤ 1);
// the order-n term of G is the gradient of an n-th solid harmonic, ≤ (n + 1)|s|^n/|r|^(n+2). So
// the remainder after order p is ≤ Σ_(n>p) (n+1) ρ^n/d^(n+2) ≤ (p + 2) ρ^(p+1)/(d − ρ)^(p+3)
// for |s| ≤ ρ < d, and with |dl × ΔG| ≤ |dl| |ΔG| a cell's error at distance d is at most
// (p + 2)/(4π) Σ |Γ_i| l_i ρ_i^(p+1) / (d − ρ_cell)^(p+3). The Scully kernel's softened
// derivatives are smaller (|r|² + δ² ≥ |r|²), so the bound holds for it too.
// The Vatistas core adds the expansion's kernel error: its segment formula is the same integral
// with |r|² → |r|² + σ, σ = √(h⁴ + r_c⁴) − h² ≤ min(r_c², r_c⁴/(2h²)), h the distance to the
// segment's line (not to the segment: a target beside a filament is at h ≈ its offset from every
// piece of it, however far along). With |dl × r| = l h, 1 − (1 + σ/|r|²)^(−3/2) ≤ 1.5 σ/|r|² and
// h σ ≤ r_c³/√2, a cell errs by a further ≤ (1.5/√2)/(4π) Σ |Γ_i| l_i r_c,i³ / gap⁵. Lamb–Oseen's
// σ ∝ exp(−α h²/r_c²) and Rankine's σ = 0 outside r_c are negligible beyond κ = 5 core radii.
#include "rotorwake/solver/segment_tree.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "segment_block.h"
#include "segment_kernel.h"

namespace rotorwake::solver {
namespace {

using internal::PreparedSegments;
using internal::PreparedSegmentsT;

// Index of the symmetric pair (l, m) in a 6-vector: xx xy xz yy yz zz.
constexpr int Sym(int l, int m) {
  constexpr int kIdx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
  return kIdx[l][m];
}

// Index of the symmetric triple (l, m, n) in a 10-vector: xxx xxy xxz xyy xyz xzz yyy yyz yzz zzz.
constexpr int Sym3(int l, int m, int n) {
  constexpr int kIdx[3][3][3] = {{{0, 1, 2}, {1, 3, 4}, {2, 4, 5}},
                                 {{1, 3, 4}, {3, 6, 7}, {4, 7, 8}},
                                 {{2, 4, 5}, {4, 7, 8}, {5, 8, 9}}};
  return kIdx[l][m][n];
}

// Moments of one cell about its centre (see the file comment), plus the contractions the
// evaluation needs: w_i = ε_ijk D_jk, T_j = Q_jll, U_jk = O_jkll and u_i = ε_ijk U_jk.
// Constructed uninitialised (a 10⁶-segment tree holds 80 MB of them: zeroing them in one thread
// before the parallel upward pass cost more than the pass); Clear() before use.
struct Moments {
  std::array<double, 3> m;
  std::array<double, 9> d;   // d[3 j + l]
  std::array<double, 18> q;  // q[6 j + Sym(l, m)]
  std::array<double, 30> o;  // o[10 j + Sym3(l, m, n)]
  std::array<double, 3> w;
  std::array<double, 3> t;
  std::array<double, 9> u3;  // U_jk, u3[3 j + k]
  std::array<double, 3> u;

  Moments() {}  // NOLINT: deliberately leaves the members uninitialised
  void Clear() {
    for (auto* a : {m.data(), w.data(), t.data(), u.data()}) std::fill(a, a + 3, 0.0);
    d.fill(0.0), q.fill(0.0), o.fill(0.0), u3.fill(0.0);
  }

  void AddSegment(double gamma, const double mid[3], const double l[3]) {
    for (int j = 0; j < 3; ++j) {
      const double gl = gamma * l[j];
      m[j] += gl;
      for (int a = 0; a < 3; ++a) {
        d[3 * j + a] += gl * mid[a];
        for (int b = a; b < 3; ++b) {
          q[6 * j + Sym(a, b)] += gl * (mid[a] * mid[b] + l[a] * l[b] / 12.0);
          for (int c = b; c < 3; ++c) {
            o[10 * j + Sym3(a, b, c)] +=
                gl * (mid[a] * mid[b] * mid[c] +
                      (l[a] * l[b] * mid[c] + l[a] * mid[b] * l[c] + mid[a] * l[b] * l[c]) / 12.0);
          }
        }
      }
    }
  }

  // Adds `child`, taken about a centre offset by δ = c_child − c from this one's:
  // s' = s + δ ⇒ D' = D + M δ, Q'_jlm = Q_jlm + D_jl δ_m + D_jm δ_l + M_j δ_l δ_m,
  // O'_jlmn = O_jlmn + (Q_jlm δ_n + Q_jln δ_m + Q_jmn δ_l) + (D_jl δ_m δ_n + D_jm δ_l δ_n
  //           + D_jn δ_l δ_m) + M_j δ_l δ_m δ_n.
  void AddShifted(const Moments& child, const double delta[3]) {
    for (int j = 0; j < 3; ++j) {
      m[j] += child.m[j];
      for (int a = 0; a < 3; ++a) {
        d[3 * j + a] += child.d[3 * j + a] + child.m[j] * delta[a];
        for (int b = a; b < 3; ++b) {
          q[6 * j + Sym(a, b)] += child.q[6 * j + Sym(a, b)] + child.d[3 * j + a] * delta[b] +
                                  child.d[3 * j + b] * delta[a] + child.m[j] * delta[a] * delta[b];
          for (int c = b; c < 3; ++c) {
            const double* cq = child.q.data() + 6 * j;
            const double* cd = child.d.data() + 3 * j;
            o[10 * j + Sym3(a, b, c)] += child.o[10 * j + Sym3(a, b, c)] +
                                         cq[Sym(a, b)] * delta[c] + cq[Sym(a, c)] * delta[b] +
                                         cq[Sym(b, c)] * delta[a] + cd[a] * delta[b] * delta[c] +
                                         cd[b] * delta[a] * delta[c] + cd[c] * delta[a] * delta[b] +
                                         child.m[j] * delta[a] * delta[b] * delta[c];
          }
        }
      }
    }
  }

  void Finish() {
    w = {d[3 * 1 + 2] - d[3 * 2 + 1], d[3 * 2 + 0] - d[3 * 0 + 2], d[3 * 0 + 1] - d[3 * 1 + 0]};
    for (int j = 0; j < 3; ++j) {
      t[j] = q[6 * j + Sym(0, 0)] + q[6 * j + Sym(1, 1)] + q[6 * j + Sym(2, 2)];
      for (int k = 0; k < 3; ++k) {
        u3[3 * j + k] =
            o[10 * j + Sym3(k, 0, 0)] + o[10 * j + Sym3(k, 1, 1)] + o[10 * j + Sym3(k, 2, 2)];
      }
    }
    u = {u3[3 * 1 + 2] - u3[3 * 2 + 1], u3[3 * 2 + 0] - u3[3 * 0 + 2],
         u3[3 * 0 + 1] - u3[3 * 1 + 0]};
  }
};

struct Node {
  std::size_t begin = 0, end = 0;  // item range in tree order
  int left = -1, right = -1;       // children (both or neither)
  double c[3] = {0, 0, 0};         // centre
  double radius = 0;               // every item (segment endpoint / target) within this of c
  double core = 0;                 // largest core radius of the cell's segments (sources only)
  double soft2 = 0;        // δ² of the far field's kernel r/(r² + δ²)^(3/2) (Scully only)
  double soft_weight = 0;  // Σ |Γ| |l| behind soft2
  double bound = 0;        // B_(p+1) = Σ |Γ| l ρ^(p+1) about c (ρ: a segment's farther end)
  double core_bound = 0;   // Σ |Γ| l r_c³ (Vatistas only: the core's far-field error)
  bool leaf() const { return left < 0; }
};

// Subtrees above this many items are built as OpenMP tasks (the build is O(N log N) and at 10⁶
// segments a serial one was a quarter of the tree's CPU time, docs/PERFORMANCE.md).
constexpr std::size_t kTaskItems = 16384;

// k-d tree on the keys (x, y, z)[perm[k]]: median split along the longest extent of the keys'
// box until a node holds ≤ leaf items. Nodes are numbered in depth-first pre-order (a child
// after its parent), and a left-to-right walk visits the leaves in increasing `begin`.
// nth_element with the index as tie-break: deterministic for given input. Depth ≈ log2(n/leaf).
// Large subtrees are built by tasks into their own node lists, spliced in pre-order afterwards,
// so the tree (numbering included) is the same for any thread count.
class KdBuilder {
 public:
  KdBuilder(const std::vector<double>& x, const std::vector<double>& y,
            const std::vector<double>& z, std::size_t leaf, std::vector<std::size_t>* perm,
            std::vector<Node>* nodes)
      : keys_{&x, &y, &z}, leaf_(std::max<std::size_t>(leaf, 1)), perm_(*perm) {
    const std::size_t n = x.size();
    perm_.resize(n);
    for (std::size_t k = 0; k < n; ++k) perm_[k] = k;
    nodes->clear();
    if (n == 0) return;
#pragma omp parallel if (n > kTaskItems)
#pragma omp single
    *nodes = BuildSubtree(0, n);
  }

 private:
  // The subtree over [begin, end), numbered from 0.
  std::vector<Node> BuildSubtree(std::size_t begin, std::size_t end) {
    std::vector<Node> out;
    if (end - begin <= kTaskItems) {
      out.reserve(4 * ((end - begin) / leaf_ + 1));
      Build(begin, end, &out);
      return out;
    }
    std::size_t mid = 0;
    out.push_back(Node{begin, end});
    if (!Split(begin, end, &mid)) return out;
    std::vector<Node> left, right;
#pragma omp task default(shared)
    left = BuildSubtree(begin, mid);
    right = BuildSubtree(mid, end);
#pragma omp taskwait
    out.reserve(1 + left.size() + right.size());
    Append(left, 1, &out);
    Append(right, static_cast<int>(1 + left.size()), &out);
    out[0].left = 1;
    out[0].right = static_cast<int>(1 + left.size());
    return out;
  }

  static void Append(const std::vector<Node>& sub, int offset, std::vector<Node>* out) {
    for (Node n : sub) {
      if (!n.leaf()) n.left += offset, n.right += offset;
      out->push_back(n);
    }
  }

  // Serial build of [begin, end) into `out` (ids relative to out's start).
  int Build(std::size_t begin, std::size_t end, std::vector<Node>* out) {
    const int id = static_cast<int>(out->size());
    out->push_back(Node{begin, end});
    std::size_t mid = 0;
    if (!Split(begin, end, &mid)) return id;
    const int left = Build(begin, mid, out);
    const int right = Build(mid, end, out);
    (*out)[id].left = left;
    (*out)[id].right = right;
    return id;
  }

  // Median split of [begin, end) along the keys' longest extent; false for a leaf.
  bool Split(std::size_t begin, std::size_t end, std::size_t* mid) {
    if (end - begin <= leaf_) return false;
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = (*keys_[a])[perm_[begin]];
    for (std::size_t k = begin; k < end; ++k) {
      for (int a = 0; a < 3; ++a) {
        const double v = (*keys_[a])[perm_[k]];
        lo[a] = std::min(lo[a], v);
        hi[a] = std::max(hi[a], v);
      }
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a) {
      if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
    }
    if (!(hi[axis] > lo[axis])) return false;  // all keys coincide: one leaf
    const std::vector<double>& key = *keys_[axis];
    *mid = begin + (end - begin) / 2;
    std::nth_element(perm_.begin() + static_cast<std::ptrdiff_t>(begin),
                     perm_.begin() + static_cast<std::ptrdiff_t>(*mid),
                     perm_.begin() + static_cast<std::ptrdiff_t>(end),
                     [&key](std::size_t a, std::size_t b) {
                       return key[a] < key[b] || (key[a] == key[b] && a < b);
                     });
    return true;
  }

  const std::vector<double>* keys_[3];
  std::size_t leaf_;
  std::vector<std::size_t>& perm_;
};

// Coordinates of one point per item (a target, or one end of every segment).
struct Points {
  const double *x, *y, *z;
};

// Centre of the box of the items [begin, end) of every set in `sets` and the largest distance
// from it (a segment's sphere must hold both of its ends).
void BoundingSphere(std::initializer_list<Points> sets, std::size_t begin, std::size_t end,
                    Node* node) {
  const Points& p0 = *sets.begin();
  double lo[3] = {p0.x[begin], p0.y[begin], p0.z[begin]}, hi[3] = {lo[0], lo[1], lo[2]};
  for (const Points& p : sets) {
    for (std::size_t k = begin; k < end; ++k) {
      lo[0] = std::min(lo[0], p.x[k]), hi[0] = std::max(hi[0], p.x[k]);
      lo[1] = std::min(lo[1], p.y[k]), hi[1] = std::max(hi[1], p.y[k]);
      lo[2] = std::min(lo[2], p.z[k]), hi[2] = std::max(hi[2], p.z[k]);
    }
  }
  for (int a = 0; a < 3; ++a) node->c[a] = 0.5 * (lo[a] + hi[a]);
  double r2 = 0;
  for (const Points& p : sets) {
    for (std::size_t k = begin; k < end; ++k) {
      const double dx = p.x[k] - node->c[0], dy = p.y[k] - node->c[1], dz = p.z[k] - node->c[2];
      r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
    }
  }
  node->radius = std::sqrt(r2);
}

// Contractions used by the far field (always inlined so that the target loop vectorises).
// P_jk = Q_jkm r_m.
[[gnu::always_inline]] inline double Pjk(const double* q, int j, int k, double rx, double ry,
                                         double rz) {
  return q[6 * j + Sym(k, 0)] * rx + q[6 * j + Sym(k, 1)] * ry + q[6 * j + Sym(k, 2)] * rz;
}
// The quadratic monomials (x², 2xy, 2xz, y², 2yz, z²) of r (scalars, not an array, so that
// the vectoriser keeps them in registers).
struct Quad {
  double xx, xy, xz, yy, yz, zz;
};
// Σ_lm S_(lm) r_l r_m for a symmetric 6-vector S.
[[gnu::always_inline]] inline double Contract2(const double* s, const Quad& r) {
  return s[0] * r.xx + s[1] * r.xy + s[2] * r.xz + s[3] * r.yy + s[4] * r.yz + s[5] * r.zz;
}
// V_jk = O_jkmn r_m r_n.
[[gnu::always_inline]] inline double Vjk(const double* o, int j, int k, const Quad& r) {
  const double* s = o + 10 * j;
  return s[Sym3(k, 0, 0)] * r.xx + s[Sym3(k, 0, 1)] * r.xy + s[Sym3(k, 0, 2)] * r.xz +
         s[Sym3(k, 1, 1)] * r.yy + s[Sym3(k, 1, 2)] * r.yz + s[Sym3(k, 2, 2)] * r.zz;
}
// Σ_lmn S_(lmn) r_l r_m r_n for a symmetric 10-vector S (multiplicities 1, 3, 6).
[[gnu::always_inline]] inline double Contract3(const double* s, double rx, double ry, double rz,
                                               const Quad& r) {
  return s[0] * rx * r.xx + s[6] * ry * r.yy + s[9] * rz * r.zz +
         3.0 * (s[1] * r.xx * ry + s[2] * r.xx * rz + s[3] * rx * r.yy + s[5] * rx * r.zz +
                s[7] * r.yy * rz + s[8] * ry * r.zz) +
         3.0 * s[4] * rx * r.yz;
}

// Unscaled (no 1/4π) far-field velocity of `cells` at the block's nt targets (tx, ty, tz),
// vectorised over the targets; per target the cells are added in list order (deterministic).
//   order 0:  M × r / r³
//   order 1:  − w / r³ + 3 (D r) × r / r⁵
//   order 2:  − 3 z / r⁵ − 3/2 (T × r) / r⁵ + 15/2 (q × r) / r⁷,
//   order 3:  3/2 u / r⁵ − 15/2 y / r⁷ − 15/2 ((U r) × r) / r⁷ + 35/2 (o × r) / r⁹,
// with z_i = ε_ijk Q_jkm r_m, q_j = Q_jlm r_l r_m, y_i = ε_ijk O_jkmn r_m r_n,
// o_j = O_jlmn r_l r_m r_n (docs/wake-core.md "Tree code").
template <int P>
ROTORWAKE_KERNEL_CLONES void AddFarField(const std::vector<Node>& nodes,
                                         const std::vector<Moments>& moments,
                                         const std::vector<int>& cells, const double* tx,
                                         const double* ty, const double* tz, std::size_t nt,
                                         double* su, double* sv, double* sw) {
  for (const int id : cells) {
    const Node& n = nodes[id];
    const Moments& mo = moments[id];
    const double cx = n.c[0], cy = n.c[1], cz = n.c[2], soft2 = n.soft2;
    const double mx = mo.m[0], my = mo.m[1], mz = mo.m[2];
    const double* d = mo.d.data();
    const double* q = mo.q.data();
    const double wx = mo.w[0], wy = mo.w[1], wz = mo.w[2];
    const double tqx = mo.t[0], tqy = mo.t[1], tqz = mo.t[2];
    const double* oc = mo.o.data();
    const double* u3 = mo.u3.data();
    const double ux = mo.u[0], uy = mo.u[1], uz = mo.u[2];
#pragma omp simd
    for (std::size_t i = 0; i < nt; ++i) {
      const double rx = tx[i] - cx, ry = ty[i] - cy, rz = tz[i] - cz;
      // ρ² = r² + δ²: the powers of 1/ρ below are those of the (regularised) kernel's derivatives.
      const double r2 = rx * rx + ry * ry + rz * rz + soft2;
      const double ir2 = 1.0 / r2;
      const double ir3 = ir2 / std::sqrt(r2);
      // order 0
      double ax = (my * rz - mz * ry) * ir3;
      double ay = (mz * rx - mx * rz) * ir3;
      double az = (mx * ry - my * rx) * ir3;
      if constexpr (P >= 1) {
        const double ir5 = ir3 * ir2;
        const double drx = d[0] * rx + d[1] * ry + d[2] * rz;
        const double dry = d[3] * rx + d[4] * ry + d[5] * rz;
        const double drz = d[6] * rx + d[7] * ry + d[8] * rz;
        ax += -wx * ir3 + 3.0 * (dry * rz - drz * ry) * ir5;
        ay += -wy * ir3 + 3.0 * (drz * rx - drx * rz) * ir5;
        az += -wz * ir3 + 3.0 * (drx * ry - dry * rx) * ir5;
        if constexpr (P >= 2) {
          const double ir7 = ir5 * ir2;
          // P_jk = Q_jkm r_m, only the off-diagonal entries enter z = ε_ijk P_jk.
          const double zx = Pjk(q, 1, 2, rx, ry, rz) - Pjk(q, 2, 1, rx, ry, rz);
          const double zy = Pjk(q, 2, 0, rx, ry, rz) - Pjk(q, 0, 2, rx, ry, rz);
          const double zz = Pjk(q, 0, 1, rx, ry, rz) - Pjk(q, 1, 0, rx, ry, rz);
          const Quad rr{rx * rx, 2.0 * rx * ry, 2.0 * rx * rz, ry * ry, 2.0 * ry * rz, rz * rz};
          const double qx = Contract2(q, rr), qy = Contract2(q + 6, rr), qz = Contract2(q + 12, rr);
          ax +=
              -3.0 * zx * ir5 - 1.5 * (tqy * rz - tqz * ry) * ir5 + 7.5 * (qy * rz - qz * ry) * ir7;
          ay +=
              -3.0 * zy * ir5 - 1.5 * (tqz * rx - tqx * rz) * ir5 + 7.5 * (qz * rx - qx * rz) * ir7;
          az +=
              -3.0 * zz * ir5 - 1.5 * (tqx * ry - tqy * rx) * ir5 + 7.5 * (qx * ry - qy * rx) * ir7;
          if constexpr (P >= 3) {
            const double ir9 = ir7 * ir2;
            // V_jk = O_jkmn r_m r_n (off-diagonal entries only), o_j = O_jlmn r_l r_m r_n.
            const double yx = Vjk(oc, 1, 2, rr) - Vjk(oc, 2, 1, rr);
            const double yy3 = Vjk(oc, 2, 0, rr) - Vjk(oc, 0, 2, rr);
            const double yz3 = Vjk(oc, 0, 1, rr) - Vjk(oc, 1, 0, rr);
            const double ox = Contract3(oc, rx, ry, rz, rr),
                         oy = Contract3(oc + 10, rx, ry, rz, rr),
                         oz = Contract3(oc + 20, rx, ry, rz, rr);
            const double urx = u3[0] * rx + u3[1] * ry + u3[2] * rz;
            const double ury = u3[3] * rx + u3[4] * ry + u3[5] * rz;
            const double urz = u3[6] * rx + u3[7] * ry + u3[8] * rz;
            ax += 1.5 * ux * ir5 - 7.5 * yx * ir7 - 7.5 * (ury * rz - urz * ry) * ir7 +
                  17.5 * (oy * rz - oz * ry) * ir9;
            ay += 1.5 * uy * ir5 - 7.5 * yy3 * ir7 - 7.5 * (urz * rx - urx * rz) * ir7 +
                  17.5 * (oz * rx - ox * rz) * ir9;
            az += 1.5 * uz * ir5 - 7.5 * yz3 * ir7 - 7.5 * (urx * ry - ury * rx) * ir7 +
                  17.5 * (ox * ry - oy * rx) * ir9;
          }
        }
      }
      su[i] += ax;
      sv[i] += ay;
      sw[i] += az;
    }
  }
}

// The order AddFarFieldOrder evaluates for options.multipole_order.
int ExpansionOrder(int multipole_order) {
  return multipole_order >= 0 && multipole_order <= 2 ? multipole_order : 3;
}

void AddFarFieldOrder(int order, const std::vector<Node>& nodes,
                      const std::vector<Moments>& moments, const std::vector<int>& cells,
                      const double* tx, const double* ty, const double* tz, std::size_t nt,
                      double* su, double* sv, double* sw) {
  switch (order) {
    case 0:
      return AddFarField<0>(nodes, moments, cells, tx, ty, tz, nt, su, sv, sw);
    case 1:
      return AddFarField<1>(nodes, moments, cells, tx, ty, tz, nt, su, sv, sw);
    case 2:
      return AddFarField<2>(nodes, moments, cells, tx, ty, tz, nt, su, sv, sw);
    default:
      return AddFarField<3>(nodes, moments, cells, tx, ty, tz, nt, su, sv, sw);
  }
}

}  // namespace

struct SegmentTree::Impl {
  CoreModel model = CoreModel::kVatistas2;
  SegmentTreeOptions options;
  PreparedSegments segments;  // tree order, absolute coordinates
  std::vector<Node> nodes;
  std::vector<Moments> moments;

  template <typename T>
  void Evaluate(const PointArrays& targets, VelocityArrays* out, SegmentTreeStats* stats) const;
  // The evaluation proper: `error_bound` is 4π ε V (the unscaled far field's allowed truncation
  // bound per cell; 0: θ alone), `block` the targets per block.
  template <typename T>
  void EvaluateWith(const PointArrays& targets, VelocityArrays* out, SegmentTreeStats* stats,
                    double error_bound, std::size_t block) const;
  // V of SegmentTreeOptions::tolerance: the RMS speed the sources induce at the midpoints of
  // kSpeedSample evenly strided segments (input order), evaluated at θ alone, one target a block
  // (≪ 1 % of an evaluation). A property of the sources, not of the targets, so that any split
  // of the targets (MPI ranks, separate calls) sees the same cells.
  double ReferenceSpeed(const std::vector<double>& mx, const std::vector<double>& my,
                        const std::vector<double>& mz) const;
  double error_bound = 0;  // 4π ε V, unscaled like the far field (0: θ alone)
};

namespace {

// Bounding spheres, core radii and moments of every cell, children before parents (OpenMP tasks
// over the large subtrees; each node depends only on its own subtree, so the bits do not depend
// on the thread count).
struct UpwardPass {
  const SegmentArrays& sorted;        // the segments in tree order
  const std::vector<double>& weight;  // |Γ| l of each, tree order
  int order;                          // p of the expansion (B_(p+1) for the error bound)
  bool bounds;                        // form B_(p+1) (SegmentTreeOptions::tolerance > 0)
  bool soften;      // Scully: far field with the Rosenhead–Moore kernel (segment_tree.h)
  bool core_error;  // Vatistas: bound the core's far-field error (file comment)
  std::vector<Node>& nodes;
  std::vector<Moments>& moments;

  void Run(int id) {
    Node& node = nodes[id];
    if (!node.leaf()) {
      if (node.end - node.begin > kTaskItems) {
#pragma omp task default(shared)
        Run(node.left);
        Run(node.right);
#pragma omp taskwait
      } else {
        Run(node.left);
        Run(node.right);
      }
    }
    Finish(node, moments[id]);
  }

  void Finish(Node& node, Moments& mo) const {
    mo.Clear();
    BoundingSphere({{sorted.ax.data(), sorted.ay.data(), sorted.az.data()},
                    {sorted.bx.data(), sorted.by.data(), sorted.bz.data()}},
                   node.begin, node.end, &node);
    // B_(p+1) over the cell's own segments (max |s| on a segment is at one of its ends).
    for (std::size_t k = node.begin; bounds && k < node.end; ++k) {
      auto dist2 = [&node](double x, double y, double z) {
        return (x - node.c[0]) * (x - node.c[0]) + (y - node.c[1]) * (y - node.c[1]) +
               (z - node.c[2]) * (z - node.c[2]);
      };
      const double r2 = std::max(dist2(sorted.ax[k], sorted.ay[k], sorted.az[k]),
                                 dist2(sorted.bx[k], sorted.by[k], sorted.bz[k]));
      double rp = (order % 2 == 0) ? std::sqrt(r2) : 1.0;  // ρ^(p+1) = (ρ²)^((p+1)/2)
      for (int e = 0; e < (order + 1) / 2; ++e) rp *= r2;
      node.bound += weight[k] * rp;
    }
    double weighted_soft2 = 0;
    if (node.leaf()) {
      for (std::size_t k = node.begin; k < node.end; ++k) {
        const double rc = sorted.core_radius_m[k];
        const double l[3] = {sorted.bx[k] - sorted.ax[k], sorted.by[k] - sorted.ay[k],
                             sorted.bz[k] - sorted.az[k]};
        const double mid[3] = {0.5 * (sorted.ax[k] + sorted.bx[k]) - node.c[0],
                               0.5 * (sorted.ay[k] + sorted.by[k]) - node.c[1],
                               0.5 * (sorted.az[k] + sorted.bz[k]) - node.c[2]};
        mo.AddSegment(sorted.gamma_m2_s[k], mid, l);
        node.core = std::max(node.core, rc);
        const double w = weight[k];
        node.soft_weight += w;
        weighted_soft2 += w * rc * rc;
        if (core_error) node.core_bound += w * rc * rc * rc;
      }
    } else {
      for (const int child : {node.left, node.right}) {
        const Node& c = nodes[child];
        const double delta[3] = {c.c[0] - node.c[0], c.c[1] - node.c[1], c.c[2] - node.c[2]};
        mo.AddShifted(moments[child], delta);
        node.core = std::max(node.core, c.core);
        node.soft_weight += c.soft_weight;
        node.core_bound += c.core_bound;
        weighted_soft2 += c.soft_weight * c.soft2;
      }
    }
    mo.Finish();
    // δ² = the |Γ| l-weighted mean r_c² of the cell (exact where the cell's cores are equal).
    if (soften && node.soft_weight > 0) node.soft2 = weighted_soft2 / node.soft_weight;
  }
};

// When a source cell is far from a target block (file comment): the opening angle θ, the core
// clearance κ (segment_tree.h) and, when error_bound > 0, the error bound with expansion order p.
struct InteractionCriteria {
  double inv_theta = 1.0;
  double clearance = 0.0;
  double error_bound = 0.0;
  int order = 0;
};

// The interaction list of target block `blk`: the far cells (taken as their expansions) and the
// ranges of near segments (summed directly), depth first, left before right, so that near
// ranges come in tree order. `stack` is scratch.
void BuildInteractionList(const std::vector<Node>& nodes, const Node& blk,
                          const InteractionCriteria& k, std::vector<int>* stack,
                          std::vector<int>* far,
                          std::vector<std::pair<std::size_t, std::size_t>>* near) {
  // Cell c is far if (p + 2) B_(p+1)/gap^(p+3) + (1.5/√2) Σ|Γ|l r_c³/gap⁵ ≤ error_bound,
  // gap = d_min − ρ_c (file comment).
  constexpr double kCoreBound = 1.0606601717798212;  // 1.5/√2
  const bool bounded = k.error_bound > 0;
  far->clear();
  near->clear();
  stack->assign(1, 0);
  while (!stack->empty()) {
    const int id = stack->back();
    stack->pop_back();
    const Node& c = nodes[id];
    const double dx = c.c[0] - blk.c[0], dy = c.c[1] - blk.c[1], dz = c.c[2] - blk.c[2];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double gap = dist - c.radius - blk.radius;  // d_min − ρ_c
    bool within_bound = true;
    if (bounded && gap > 0) {
      const double ig2 = 1.0 / (gap * gap);
      double ig_p3 = ig2 / gap;  // gap^−(p+3)
      for (int e = 0; e < k.order; ++e) ig_p3 /= gap;
      within_bound =
          (k.order + 2) * c.bound * ig_p3 + kCoreBound * c.core_bound * ig2 * ig2 / gap <=
          k.error_bound;
    }
    if (dist > c.radius * k.inv_theta + blk.radius && gap >= k.clearance * c.core && within_bound) {
      far->push_back(id);  // every target of the block sees the cell within θ
    } else if (c.leaf()) {
      if (!near->empty() && near->back().second == c.begin) {
        near->back().second = c.end;
      } else {
        near->emplace_back(c.begin, c.end);
      }
    } else {
      stack->push_back(c.right);
      stack->push_back(c.left);
    }
  }
}

}  // namespace

SegmentTree::SegmentTree(const SegmentArrays& s, CoreModel model, const SegmentTreeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& t = *impl_;
  t.model = model;
  t.options = options;
  const std::size_t n = s.size();
  const bool parallel = n > kTaskItems;
  std::vector<double> mx(n), my(n), mz(n);
#pragma omp parallel for if (parallel)
  for (std::size_t j = 0; j < n; ++j) {
    mx[j] = 0.5 * (s.ax[j] + s.bx[j]);
    my[j] = 0.5 * (s.ay[j] + s.by[j]);
    mz[j] = 0.5 * (s.az[j] + s.bz[j]);
  }
  std::vector<std::size_t> perm;
  KdBuilder(mx, my, mz, options.leaf_segments, &perm, &t.nodes);
  SegmentArrays sorted;
  for (auto* v : {&sorted.ax, &sorted.ay, &sorted.az, &sorted.bx, &sorted.by, &sorted.bz,
                  &sorted.gamma_m2_s, &sorted.core_radius_m}) {
    v->resize(n);
  }
#pragma omp parallel for if (parallel)
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t j = perm[k];
    sorted.ax[k] = s.ax[j];
    sorted.ay[k] = s.ay[j];
    sorted.az[k] = s.az[j];
    sorted.bx[k] = s.bx[j];
    sorted.by[k] = s.by[j];
    sorted.bz[k] = s.bz[j];
    sorted.gamma_m2_s[k] = s.gamma_m2_s[j];
    sorted.core_radius_m[k] = s.core_radius_m[j];
  }
  t.segments = internal::PrepareSegments(sorted, model);
  std::vector<double> weight(n);
#pragma omp parallel for if (parallel)
  for (std::size_t k = 0; k < n; ++k) {
    weight[k] = std::abs(sorted.gamma_m2_s[k]) * std::sqrt(t.segments.l2[k]);
  }
  t.moments.resize(t.nodes.size());
  if (t.nodes.empty()) return;
  UpwardPass up{sorted,
                weight,
                ExpansionOrder(options.multipole_order),
                options.tolerance > 0,
                model == CoreModel::kScully,
                model == CoreModel::kVatistas2,
                t.nodes,
                t.moments};
#pragma omp parallel if (parallel)
#pragma omp single
  up.Run(0);
  if (options.tolerance > 0) {
    t.error_bound = options.tolerance * t.ReferenceSpeed(mx, my, mz) / internal::kInv4Pi;
  }
}

SegmentTree::~SegmentTree() = default;

std::size_t SegmentTree::num_cells() const { return impl_->nodes.size(); }

void SegmentTree::AddInducedVelocity(const PointArrays& targets, VelocityArrays* out,
                                     SegmentTreeStats* stats) const {
  if (impl_->options.single_precision_near) {
    impl_->Evaluate<float>(targets, out, stats);
  } else {
    impl_->Evaluate<double>(targets, out, stats);
  }
}

// Targets in the sample behind SegmentTreeOptions::tolerance's reference speed.
constexpr std::size_t kSpeedSample = 256;

double SegmentTree::Impl::ReferenceSpeed(const std::vector<double>& mx,
                                         const std::vector<double>& my,
                                         const std::vector<double>& mz) const {
  const std::size_t n = mx.size(), ns = std::min(n, kSpeedSample);
  PointArrays sample;
  sample.resize(ns);
  for (std::size_t i = 0; i < ns; ++i) {
    const std::size_t j = i * n / ns;
    sample.x[i] = mx[j], sample.y[i] = my[j], sample.z[i] = mz[j];
  }
  VelocityArrays v;
  v.resize(ns);
  EvaluateWith<double>(sample, &v, nullptr, 0.0, 1);
  double sum = 0;
  for (std::size_t i = 0; i < ns; ++i) sum += v.x[i] * v.x[i] + v.y[i] * v.y[i] + v.z[i] * v.z[i];
  return std::sqrt(sum / static_cast<double>(ns));
}

template <typename T>
void SegmentTree::Impl::Evaluate(const PointArrays& targets, VelocityArrays* out,
                                 SegmentTreeStats* stats) const {
  if (stats) *stats = SegmentTreeStats{};
  if (targets.size() == 0 || segments.size() == 0) return;
  EvaluateWith<T>(targets, out, stats, error_bound, options.target_block);
}

template <typename T>
void SegmentTree::Impl::EvaluateWith(const PointArrays& targets, VelocityArrays* out,
                                     SegmentTreeStats* stats, double error_bound,
                                     std::size_t block) const {
  const std::size_t nt = targets.size();
  // Target blocks: leaves of a k-d tree on the targets, copied contiguously in block order.
  std::vector<std::size_t> perm;
  std::vector<Node> tnodes;
  KdBuilder(targets.x, targets.y, targets.z, block, &perm, &tnodes);
  PointArrays sorted;
  sorted.resize(nt);
  for (std::size_t k = 0; k < nt; ++k) {
    sorted.x[k] = targets.x[perm[k]];
    sorted.y[k] = targets.y[perm[k]];
    sorted.z[k] = targets.z[perm[k]];
  }
  std::vector<Node> blocks;
  for (Node& n : tnodes) {
    if (!n.leaf()) continue;
    BoundingSphere({{sorted.x.data(), sorted.y.data(), sorted.z.data()}}, n.begin, n.end, &n);
    blocks.push_back(n);
  }
  const int order = ExpansionOrder(options.multipole_order);
  const InteractionCriteria criteria{1.0 / options.opening_angle, options.core_clearance,
                                     error_bound, order};
  const std::size_t nblocks = blocks.size();
  double near_count = 0, far_count = 0;
  const bool parallel = static_cast<double>(segments.size()) * static_cast<double>(nt) > 1e5;
#pragma omp parallel if (parallel) reduction(+ : near_count, far_count)
  {
    std::vector<int> stack, far;
    std::vector<std::pair<std::size_t, std::size_t>> near;
    PreparedSegmentsT<T> local;  // the block's near sources, relative to its centre
    std::vector<double> su, sv, sw;
    std::vector<T> lx, ly, lz;
#pragma omp for schedule(dynamic, 1)
    for (std::size_t b = 0; b < nblocks; ++b) {
      const Node& blk = blocks[b];
      BuildInteractionList(nodes, blk, criteria, &stack, &far, &near);
      std::size_t nn = 0;
      for (const auto& r : near) nn += r.second - r.first;
      local.resize(nn);
      std::size_t k = 0;
      for (const auto& r : near) {
        internal::CopyRelative<T>(segments, r.first, r.second, blk.c, k, &local);
        k += r.second - r.first;
      }
      const std::size_t i0 = blk.begin, m = blk.end - blk.begin;
      lx.resize(m), ly.resize(m), lz.resize(m);
      for (std::size_t i = 0; i < m; ++i) {
        lx[i] = static_cast<T>(sorted.x[i0 + i] - blk.c[0]);
        ly[i] = static_cast<T>(sorted.y[i0 + i] - blk.c[1]);
        lz[i] = static_cast<T>(sorted.z[i0 + i] - blk.c[2]);
      }
      su.assign(m, 0.0), sv.assign(m, 0.0), sw.assign(m, 0.0);
      internal::SumBlock(model, local, 0, nn, lx.data(), ly.data(), lz.data(), m, su.data(),
                         sv.data(), sw.data());
      AddFarFieldOrder(order, nodes, moments, far, sorted.x.data() + i0, sorted.y.data() + i0,
                       sorted.z.data() + i0, m, su.data(), sv.data(), sw.data());
      for (std::size_t i = 0; i < m; ++i) {
        const std::size_t j = perm[i0 + i];
        out->x[j] += internal::kInv4Pi * su[i];
        out->y[j] += internal::kInv4Pi * sv[i];
        out->z[j] += internal::kInv4Pi * sw[i];
      }
      near_count += static_cast<double>(nn) * static_cast<double>(m);
      far_count += static_cast<double>(far.size()) * static_cast<double>(m);
    }
  }
  if (stats) {
    stats->cells = nodes.size();
    stats->target_blocks = nblocks;
    stats->near_interactions = near_count;
    stats->far_interactions = far_count;
  }
}

}  // namespace rotorwake::solver
