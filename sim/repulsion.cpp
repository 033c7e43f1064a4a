// Section 4.2's robot-robot repulsion over the pair list (sim/forces.h says how the list is laid out).
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "sim/fast_exp.h"
#include "sim/forces.h"

namespace polywall {

using Eigen::Matrix2Xd;

namespace {

// Robots per block of the pass, at least: its scratch arrays and the positions it reads stay in L1 or L2.
// A block also weighs the pairs of the `pad` robots before it, so it is at least 4 pads long.
constexpr int kBlockRobots = 1024;
int block_robots(const PairList& list) { return std::max(kBlockRobots, 4 * list.pad); }
// Offsets up to this are counted for the dense set; a pair farther apart in ids is always an extra.
constexpr int kMaxDenseOffset = 1 << 14;
// The padding's position: every pair with it is far past any cutoff, so its term is an exact zero, and
// its squared distance (about 1e60) is still finite.
constexpr double kFar = 1e30;

// gain exp(-|d|^2 / sigma_c^2) for d = (dx, dy): the one expression every pass uses, so that a pair's
// term has the same bits wherever it is summed.
inline double repulsion_weight(double dx, double dy, double gain, double inv_s2) {
  return gain * exp_nonpositive(std::max(-700.0, -(dx * dx + dy * dy) * inv_s2));
}

// The term of the pair (j, j + o) for robot j, for j = lo .. hi-1, where the pair is within the cutoff (else
// zero), into (tx, ty)[j - lo], and its squared distance into d2[j - lo]. One vector loop over consecutive
// robots (AVX-512 or AVX2 where the CPU has it); every build does the same IEEE operations in the same
// order (no FMA contraction: sim/CMakeLists.txt), so the bits do not depend on the CPU.
__attribute__((target_clones("avx512f", "avx2", "default"))) void offset_terms(
    const double* __restrict xs, const double* __restrict ys, int o, int lo, int hi, double gain,
    double inv_s2, double cut2, double* __restrict tx, double* __restrict ty, double* __restrict d2) {
  for (int j = lo; j < hi; ++j) {
    const double dx = xs[j] - xs[j + o], dy = ys[j] - ys[j + o], r2 = dx * dx + dy * dy;
    const double k = r2 <= cut2 ? repulsion_weight(dx, dy, gain, inv_s2) : 0.0;
    tx[j - lo] = k * dx;
    ty[j - lo] = k * dy;
    d2[j - lo] = r2;
  }
}

// Robot i's two terms at offset o, for i = 0 .. m-1 of a block: its own pair (i, i + o) at t[o + i] and
// the pair (i - o, i), whose term for robot i is the negated one at t[i]. The least squared distance of
// each robot's pairs follows, of those it is the lower robot of (up) and the others (down).
__attribute__((target_clones("avx512f", "avx2", "default"))) void add_offset_terms(
    const double* __restrict tx, const double* __restrict ty, const double* __restrict d2, int o, int m,
    double* __restrict fx, double* __restrict fy, double* __restrict up, double* __restrict down) {
  for (int i = 0; i < m; ++i) {
    fx[i] = (fx[i] + tx[o + i]) - tx[i];
    fy[i] = (fy[i] + ty[o + i]) - ty[i];
    up[i] = std::min(up[i], d2[o + i]);
    down[i] = std::min(down[i], d2[i]);
  }
}

// k_i = repulsion_weight over a block's extra pairs: one vector loop, as offset_terms is.
__attribute__((target_clones("avx512f", "avx2", "default"))) void repulsion_kernel(
    const double* __restrict dx, const double* __restrict dy, double* __restrict k, int m, double gain,
    double inv_s2) {
  for (int i = 0; i < m; ++i) k[i] = repulsion_weight(dx[i], dy[i], gain, inv_s2);
}

// What the metrics need of robot a's pair with b at squared distance d2: its collision flag, and, once per
// pair (from its lower robot), the collision count and the closest pair. On a tie the lowest (a, b) wins.
struct PairWatch {
  double col2;
  double near2 = std::numeric_limits<double>::infinity();  // max(stats.min_d2, col2): below it, look
  void see(int a, int b, double d2, PairStats& stats, std::vector<char>& collided) {
    if (d2 < col2) collided[a] = 1;
    if (b < a) return;
    if (count_pair(a, b, d2, col2, stats)) near2 = std::max(d2, col2);
  }
};

// The robots' ids run along the lattice, so a pair's id offset says whether it is dense (sim/forces.h).
// Returns which offsets up to kMaxDenseOffset are.
std::vector<char> choose_dense_offsets(int n, const std::vector<int>& found, PairList& list) {
  std::vector<int> count(std::min(n, kMaxDenseOffset) + 1, 0);
  for (size_t t = 0; t < found.size(); t += 2)
    if (const int o = found[t + 1] - found[t]; o < static_cast<int>(count.size())) count[o]++;
  std::vector<char> dense(count.size(), 0);
  list.offsets.clear();
  for (int o = 1; o < static_cast<int>(count.size()); ++o)
    if (4LL * count[o] >= n) dense[o] = 1, list.offsets.push_back(o);
  list.pad = list.offsets.empty() ? 0 : list.offsets.back();
  return dense;
}

// The pairs within list.near_radius at p, from the build's `found` (every pair within the list's radius).
void build_near_list(const Matrix2Xd& p, PairList& list) {
  const int n = static_cast<int>(p.cols());
  const double r2 = list.near_radius * list.near_radius;
  list.near_start.assign(n + 1, 0);
  list.near.clear();
  if (list.near_radius <= 0) return;
  const std::vector<int>& found = list.found;
  std::vector<int> kept;
  for (size_t t = 0; t < found.size(); t += 2) {
    const int a = found[t], b = found[t + 1];
    if ((p.col(a) - p.col(b)).squaredNorm() > r2) continue;
    kept.push_back(a), kept.push_back(b);
    list.near_start[a + 1]++, list.near_start[b + 1]++;
  }
  for (int a = 0; a < n; ++a) list.near_start[a + 1] += list.near_start[a];
  list.near.resize(list.near_start[n]);
  std::vector<int> next(list.near_start.begin(), list.near_start.end() - 1);
  for (size_t t = 0; t < kept.size(); t += 2) {
    list.near[next[kept[t]]++] = kept[t + 1];
    list.near[next[kept[t + 1]]++] = kept[t];
  }
  for (int a = 0; a < n; ++a)
    std::sort(list.near.begin() + list.near_start[a], list.near.begin() + list.near_start[a + 1]);
}

// Every pair closer than `radius`, through the cell grid; the dense offsets, then every other pair listed
// under both of its robots, in increasing partner order.
void build_pair_list(const Matrix2Xd& p, double radius, PairList& list) {
  const int n = static_cast<int>(p.cols());
  std::vector<int>& found = list.found;
  find_pairs_within(p, radius, list.grid, found);
  build_near_list(p, list);
  const std::vector<char> dense = choose_dense_offsets(n, found, list);
  list.extra_start.assign(n + 1, 0);
  size_t kept = 0;
  for (size_t t = 0; t < found.size(); t += 2) {
    if (const size_t o = found[t + 1] - found[t]; o < dense.size() && dense[o]) continue;
    list.extra_start[found[t] + 1]++;
    list.extra_start[found[t + 1] + 1]++;
    found[kept++] = found[t], found[kept++] = found[t + 1];
  }
  for (int a = 0; a < n; ++a) list.extra_start[a + 1] += list.extra_start[a];
  list.extra.resize(list.extra_start[n]);
  std::vector<int> next(list.extra_start.begin(), list.extra_start.end() - 1);  // each robot's fill position
  for (size_t t = 0; t < kept; t += 2) {
    list.extra[next[found[t]]++] = found[t + 1];
    list.extra[next[found[t + 1]]++] = found[t];
  }
  for (int a = 0; a < n; ++a)
    std::sort(list.extra.begin() + list.extra_start[a], list.extra.begin() + list.extra_start[a + 1]);
  list.built_at = p;
  list.radius = radius;
}

// Parts of near-equal work: a dense offset costs a robot about a quarter of an extra pair's scalar loop.
void split_pair_list(int parts, PairList& list) {
  const int n = static_cast<int>(list.extra_start.size()) - 1;
  const long long dense = (static_cast<long long>(list.offsets.size()) + 3) / 4 + 1;
  const long long total = dense * n + list.extra_start[n];
  list.part_start.assign(parts + 1, n);
  list.part_start[0] = 0;
  for (int q = 1, a = 0; q < parts; ++q) {
    while (a < n && dense * a + list.extra_start[a] < total * q / parts) ++a;
    list.part_start[q] = a;
  }
}

// The list stays valid while the robots have not moved apart by half the skin (sim/neighbour_grid.h).
bool pair_list_stale(const Matrix2Xd& p, double radius, double skin, const PairList& list, StepPool* pool) {
  if (list.radius != radius || list.built_at.cols() != p.cols()) return true;
  return spread_since_squared(p, list.built_at, pool) > 0.25 * skin * skin;
}

// This step's positions as two padded arrays, so a dense offset's loop reads contiguous memory and never
// leaves the arrays.
void copy_positions(const Matrix2Xd& p, PairList& list, StepPool* pool) {
  const int n = static_cast<int>(p.cols()), pad = list.pad;
  for (auto* v : {&list.xs, &list.ys}) {
    v->resize(n + 2 * pad);
    std::fill_n(v->begin(), pad, kFar);
    std::fill_n(v->end() - pad, pad, kFar);
  }
  for_ranges(pool, n, [&](int, RobotRange r) {
    for (int i = r.lo; i < r.hi; ++i) list.xs[pad + i] = p(0, i), list.ys[pad + i] = p(1, i);
  });
}

}  // namespace

void update_pair_list(const Matrix2Xd& p, const ControlDef& c, double collision_distance, int parts,
                      PairList& list, StepPool* pool) {
  const double cut = repulsion_cutoff(c), skin = kPairListSkinSigmas * c.sigma_c;
  // The safety filter's pair rows come from this list too (sim/safety.h).
  const double reach = std::max({cut, collision_distance, safety_pair_reach(c.safety)});
  const bool stale = pair_list_stale(p, reach + skin, skin, list, pool);
  if (stale) {
    list.near_radius = c.safety.filter == SafetyFilter::barrier ? c.safety.pair_range + skin : 0.0;
    build_pair_list(p, reach + skin, list);
  }
  if (stale || static_cast<int>(list.part_start.size()) != parts + 1) split_pair_list(parts, list);
  copy_positions(p, list, pool);
  list.scratch.resize(parts);
}

void merge_pair_stats(PairStats& into, const PairStats& part) {
  if (part.min_d2 < into.min_d2 ||
      (part.min_d2 == into.min_d2 && std::pair(part.min_i, part.min_j) < std::pair(into.min_i, into.min_j)))
    into.min_d2 = part.min_d2, into.min_i = part.min_i, into.min_j = part.min_j;
  into.collisions += part.collisions;
}

void add_repulsion_input(const Matrix2Xd& p, const ControlDef& c, double collision_distance, Matrix2Xd& u,
                         PairStats& stats, std::vector<char>& collided, PairList& list) {
  update_pair_list(p, c, collision_distance, 1, list);
  add_repulsion_input(c, collision_distance, u, stats, collided, list, 0);
}

void add_repulsion_input(const ControlDef& c, double collision_distance, Matrix2Xd& u, PairStats& stats,
                         std::vector<char>& collided, PairList& list, int part) {
  const double cut = repulsion_cutoff(c), reach = std::max(cut, collision_distance);
  const double inv_s2 = 1.0 / (c.sigma_c * c.sigma_c), gain = c.alpha * 2 * c.k_c * inv_s2;
  // Every pair measured counts for the metrics; only those within the cutoff (so within S) get a term.
  const double cut2 = cut * cut;
  stats = PairStats{};
  stats.min_d2 = std::numeric_limits<double>::infinity();
  PairWatch watch{collision_distance * collision_distance};
  const int lo = list.part_start[part], hi = list.part_start[part + 1];
  const double *xs = list.xs.data() + list.pad, *ys = list.ys.data() + list.pad;
  PairScratch& s = list.scratch[part];
  const int block = block_robots(list), n = static_cast<int>(u.cols());
  constexpr double kNone = std::numeric_limits<double>::infinity();
  for (auto* v : {&s.fx, &s.fy, &s.up, &s.down}) v->resize(block);
  for (auto* v : {&s.tx, &s.ty, &s.d2}) v->resize(block + list.pad);
  s.kept_end.resize(block);
  // Room for the most extras any block of the part has.
  size_t most = 0;
  for (int b0 = lo; b0 < hi; b0 += block)
    most = std::max(most,
                    static_cast<size_t>(list.extra_start[std::min(hi, b0 + block)] - list.extra_start[b0]));
  for (auto* v : {&s.ex, &s.ey, &s.k}) v->resize(std::max(v->size(), most + 1));
  for (int b0 = lo; b0 < hi; b0 += block) {
    const int b1 = std::min(hi, b0 + block), m = b1 - b0;
    std::fill_n(s.fx.begin(), m, 0.0);
    std::fill_n(s.fy.begin(), m, 0.0);
    std::fill_n(s.up.begin(), m, kNone);
    std::fill_n(s.down.begin(), m, kNone);
    // Each robot's dense terms in increasing offset, the same order whatever block or part it falls in.
    // A pair's term is weighed once, for the block's robots and the o before them, and serves both ends.
    for (const int o : list.offsets) {
      // Pairs (j, j + o) with a robot past either end of the swarm have no term.
      const int lo_j = b0 - o, j0 = std::max(lo_j, 0), j1 = std::max(j0, std::min(b1, n - o));
      for (auto [from, to] : {std::pair(lo_j, j0), std::pair(j1, b1)}) {
        std::fill(s.tx.begin() + (from - lo_j), s.tx.begin() + (to - lo_j), 0.0);
        std::fill(s.ty.begin() + (from - lo_j), s.ty.begin() + (to - lo_j), 0.0);
        std::fill(s.d2.begin() + (from - lo_j), s.d2.begin() + (to - lo_j), kNone);
      }
      offset_terms(xs, ys, o, j0, j1, gain, inv_s2, cut2, s.tx.data() + (j0 - lo_j),
                   s.ty.data() + (j0 - lo_j), s.d2.data() + (j0 - lo_j));
      add_offset_terms(s.tx.data(), s.ty.data(), s.d2.data(), o, m, s.fx.data(), s.fy.data(), s.up.data(),
                       s.down.data());
    }
    // The extras: measured one by one (the rare closer look too), weighed in one vector loop, then added.
    // Of the dense pairs, only a collision or the block's closest pair (first robot of a tie: robots come
    // in increasing index, so a later one cannot win it) needs a closer look.
    const double block_least = *std::min_element(s.up.begin(), s.up.begin() + m);
    int kept = 0;
    for (int a = b0; a < b1; ++a) {
      const double up = s.up[a - b0];
      if (std::min(up, s.down[a - b0]) < watch.col2 || (up <= block_least && up < watch.near2))
        for (const int o : list.offsets)
          for (const int b : {a - o, a + o}) {
            const double dx = xs[a] - xs[b], dy = ys[a] - ys[b];
            if (b >= 0 && b < n) watch.see(a, b, dx * dx + dy * dy, stats, collided);
          }
      for (int t = list.extra_start[a]; t < list.extra_start[a + 1]; ++t) {
        const int b = list.extra[t];
        const double dx = xs[a] - xs[b], dy = ys[a] - ys[b], d2 = dx * dx + dy * dy;
        watch.see(a, b, d2, stats, collided);
        s.ex[kept] = dx;
        s.ey[kept] = dy;
        kept += d2 <= cut2;  // no branch: which pairs go is unpredictable
      }
      s.kept_end[a - b0] = kept;
    }
    repulsion_kernel(s.ex.data(), s.ey.data(), s.k.data(), kept, gain, inv_s2);
    for (int a = b0, t = 0; a < b1; ++a) {
      double fx = s.fx[a - b0], fy = s.fy[a - b0];
      for (; t < s.kept_end[a - b0]; ++t) fx += s.k[t] * s.ex[t], fy += s.k[t] * s.ey[t];
      u(0, a) += fx;
      u(1, a) += fy;
    }
  }
  // Every pair within `reach` is measured; a farther one is not "near".
  if (stats.min_d2 > reach * reach) stats = PairStats{std::numeric_limits<double>::infinity(), -1, -1, 0};
}

}  // namespace polywall
