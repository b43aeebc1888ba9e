// Iterated local search for the ATSP.
//
// Local search: the one pure 3-opt move that keeps every segment's direction
// ("or-3opt", segment swap): cut (a,a+), (b,b+), (c,c+) in tour order and
// reconnect a -> b+ ... c -> a+ ... b -> c+. Or-opt (moving a segment of any
// length, 1-3 included) is the special case with one short segment; no
// segment is reversed, so asymmetric costs need no re-pricing. Candidates come from neighbour lists with the
// Lin–Kernighan positive-partial-gain rule; every node is searched both in tour
// direction (successor lists) and against it (predecessor lists, transposed
// costs), so each improving move is found from any of its three cuts.
//
// Kick: the orientation-preserving 4-opt move A B C D -> A D C B on short,
// nearby segments. It changes four arcs, so a single 3-opt move cannot undo
// it (the classic A C B D "double bridge" is itself an or-3opt move here).
// Reversal 2-opt is also tried, with the reversed segment re-priced exactly
// (it matters on nearly symmetric costs, e.g. travel times on a map).
// Acceptance: better-or-equal, or slightly worse by a random threshold (see
// kUphillFraction); the best tour is kept.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "atsp_detail.hpp"

namespace oto::atsp::detail {
namespace {

// Unbiased integer in [0, m) by rejection: the same sequence with every
// standard library, unlike <random>'s distributions (algorithms unspecified).
uint64_t uniform_below(std::mt19937_64& rng, uint64_t m) {
  const uint64_t threshold = (0 - m) % m;  // 2^64 mod m
  for (;;) {
    const uint64_t x = rng();
    if (x >= threshold) return x % m;
  }
}

// Kick segments are at most this long: local kicks keep most of a good tour
// and let the repair stay local (cheap) even for large n.
constexpr int kMaxKickSegment = 30;
// A worse tour is accepted if its loss is below this fraction of the best
// tour's mean |arc| times a uniform random number: a cheap, libm-free
// relative of annealing at a fixed low temperature. It lets the search leave
// plateaus that pure better-or-equal acceptance stalls on (measured on random
// 170-node instances: mean gap to the reference roughly halves).
constexpr double kUphillFraction = 0.25;

struct Neighbours {
  int k = 0;
  std::vector<int> out;  // out[i*k + r]: r-th cheapest successor of i
  std::vector<int> in;   // in[j*k + r]:  r-th cheapest predecessor of j
};

Neighbours build_neighbours(const AtspProblem& p, int size) {
  const int n = p.n;
  Neighbours nb;
  nb.k = std::min(size, n - 1);
  nb.out.resize(static_cast<size_t>(n) * nb.k);
  nb.in.resize(static_cast<size_t>(n) * nb.k);
  std::vector<int> cand;
  for (int v = 0; v < n; ++v) {
    for (int dir = 0; dir < 2; ++dir) {
      auto cost = [&](int u) { return dir == 0 ? p.at(v, u) : p.at(u, v); };
      cand.clear();
      for (int u = 0; u < n; ++u)
        if (u != v) cand.push_back(u);
      // (cost, index) is a total order: the lists do not depend on the sort algorithm.
      std::partial_sort(cand.begin(), cand.begin() + nb.k, cand.end(), [&](int x, int y) {
        const double cx = cost(x), cy = cost(y);
        return cx < cy || (cx == cy && x < y);
      });
      std::copy_n(cand.begin(), nb.k, (dir == 0 ? nb.out : nb.in).begin() + static_cast<size_t>(v) * nb.k);
    }
  }
  return nb;
}

std::vector<int> nearest_neighbour_tour(const AtspProblem& p) {
  const int n = p.n;
  std::vector<int> order{0};
  std::vector<char> used(n, 0);
  used[0] = 1;
  for (int step = 1; step < n; ++step) {
    const int from = order.back();
    int best = -1;
    for (int v = 0; v < n; ++v)
      if (!used[v] && (best < 0 || p.at(from, v) < p.at(from, best))) best = v;
    used[best] = 1;
    order.push_back(best);
  }
  return order;
}

// Array representation: O(1) next/prev/offset, O(segment) rewrites. Also
// keeps, per arc, what running it backwards would add, so that a reversed
// segment is priced exactly in O(1) (prefix sums, rebuilt lazily).
class Tour {
 public:
  Tour(const AtspProblem& p, std::vector<int> order)
      : p_(p), order_(std::move(order)), pos_(order_.size()), asym_(order_.size()) {
    for (int i = 0; i < n(); ++i) pos_[order_[i]] = i;
    reprice(0, n());
  }
  int n() const { return static_cast<int>(order_.size()); }
  int node_at(int position) const { return order_[position < n() ? position : position - n()]; }  // [0, 2n)
  int pos(int v) const { return pos_[v]; }
  int next(int v) const {
    const int q = pos_[v] + 1;
    return order_[q == n() ? 0 : q];
  }
  int prev(int v) const {
    const int q = pos_[v];
    return order_[q == 0 ? n() - 1 : q - 1];
  }
  // Steps from `from` forward to `v`, in [0, n).
  int offset(int from, int v) const {
    const int d = pos_[v] - pos_[from];
    return d < 0 ? d + n() : d;
  }
  const std::vector<int>& order() const { return order_; }

  // Overwrites positions start, start+1, ... (cyclically) with `nodes`, which
  // must be a permutation of the nodes currently there.
  void write(int start, const std::vector<int>& nodes) {
    const int len = static_cast<int>(nodes.size());
    for (int i = 0, q = start % n(); i < len; ++i, q = q + 1 == n() ? 0 : q + 1) {
      order_[q] = nodes[i];
      pos_[nodes[i]] = q;
    }
    reprice(start - 1 + n(), len + 1);
  }
  // Reverses the `len` nodes from position `start` on (cyclically).
  void reverse(int start, int len) {
    for (int i = start, j = start + len - 1; i < j; ++i, --j) {
      const int qi = i % n(), qj = j % n();
      std::swap(order_[qi], order_[qj]);
      pos_[order_[qi]] = qi;
      pos_[order_[qj]] = qj;
    }
    reprice(start - 1 + n(), len + 1);
  }

  struct Snapshot {
    std::vector<int> order;
    std::vector<double> asym;
  };
  void save(Snapshot& s) const {
    s.order = order_;
    s.asym = asym_;
  }
  void restore(const Snapshot& s) {
    order_ = s.order;
    asym_ = s.asym;
    for (int i = 0; i < n(); ++i) pos_[order_[i]] = i;
    prefix_valid_ = false;
  }

  // Sum over the arcs of the path x1 -> ... -> y of d(back) - d(forth): what
  // traversing that path backwards adds.
  double reversal_delta(int x1, int y) {
    if (!prefix_valid_) {
      prefix_.resize(n() + 1);
      prefix_[0] = 0.0;
      for (int i = 0; i < n(); ++i) prefix_[i + 1] = prefix_[i] + asym_[i];
      prefix_valid_ = true;
    }
    const int from = pos_[x1], to = pos_[y];
    return from <= to ? prefix_[to] - prefix_[from] : prefix_[n()] - prefix_[from] + prefix_[to];
  }

 private:
  // Re-prices the arcs leaving positions first, first+1, ... (count of them).
  void reprice(int first, int count) {
    for (int i = 0, q = first % n(); i < count; ++i) {
      const int next_q = q + 1 == n() ? 0 : q + 1;
      const int u = order_[q], v = order_[next_q];
      asym_[q] = p_.at(v, u) - p_.at(u, v);
      q = next_q;
    }
    prefix_valid_ = false;
  }

  const AtspProblem& p_;
  std::vector<int> order_;
  std::vector<int> pos_;
  std::vector<double> asym_;    // asym_[q]: reversal surcharge of the arc leaving position q
  std::vector<double> prefix_;  // prefix sums of asym_, valid if prefix_valid_
  bool prefix_valid_ = false;
};

class LocalSearch {
 public:
  LocalSearch(const AtspProblem& p, const Neighbours& nb, Tour& tour, double eps)
      : p_(p), nb_(nb), tour_(tour), eps_(eps), queue_(p.n), queued_(p.n, 0) {}

  void activate(int v) {
    if (queued_[v]) return;
    queued_[v] = 1;
    queue_[(head_ + count_) % queue_.size()] = v;
    ++count_;
  }
  void activate_all() {
    for (int v : tour_.order()) activate(v);
  }

  // Applies improving moves until no queued node yields one ("don't-look bits":
  // only nodes next to a change are searched again).
  void run() {
    while (count_ > 0) {
      const int a = queue_[head_];
      head_ = (head_ + 1) % queue_.size();
      --count_;
      queued_[a] = 0;
      // On success `a` is an endpoint of the move and is queued again.
      if (!improve_from<true>(a) && !improve_from<false>(a)) two_opt_from(a);
    }
  }

  // A B C D -> A D C B with |B|, |C|, |D| in [1, kMaxKickSegment], A non-empty.
  void kick(std::mt19937_64& rng) {
    const int n = tour_.n();
    const int max_len = std::max(1, std::min(kMaxKickSegment, (n - 1) / 3));
    const int start = static_cast<int>(uniform_below(rng, n)) + 1;  // first node of B
    int len[3];
    for (int& l : len) l = 1 + static_cast<int>(uniform_below(rng, max_len));
    const int c_start = start + len[0], d_start = c_start + len[1], end = d_start + len[2];
    scratch_.clear();
    for (int q = d_start; q < end; ++q) scratch_.push_back(tour_.node_at(q));
    for (int q = c_start; q < d_start; ++q) scratch_.push_back(tour_.node_at(q));
    for (int q = start; q < c_start; ++q) scratch_.push_back(tour_.node_at(q));
    for (int q : {start - 1, start, c_start - 1, c_start, d_start - 1, d_start, end - 1, end})
      activate(tour_.node_at(q));  // before the rewrite: the old arcs' endpoints
    tour_.write(start, scratch_);
  }

 private:
  // The tour seen forwards (costs as given) or backwards (costs transposed,
  // successor lists become predecessor lists). An or-3opt move in either view
  // is an or-3opt move of the real tour with the same gain.
  template <bool kForward>
  int next(int v) const { return kForward ? tour_.next(v) : tour_.prev(v); }
  template <bool kForward>
  int prev(int v) const { return kForward ? tour_.prev(v) : tour_.next(v); }
  template <bool kForward>
  double d(int i, int j) const { return kForward ? p_.at(i, j) : p_.at(j, i); }
  template <bool kForward>
  const int* candidates(int v) const {
    return (kForward ? nb_.out : nb_.in).data() + static_cast<size_t>(v) * nb_.k;
  }
  template <bool kForward>
  int offset(int from, int v) const { return kForward ? tour_.offset(from, v) : tour_.offset(v, from); }

  // Cuts (a,a1), (b,b1), (c,c1) in view order; new arcs a->b1, b->c1, c->a1.
  // The gain is accumulated in that alternating order, pruned when a partial
  // sum is not positive (some rotation of an improving move always passes).
  template <bool kForward>
  bool improve_from(int a) {
    const int n = tour_.n();
    const int a1 = next<kForward>(a);
    const double g0 = d<kForward>(a, a1);
    const int* out_a = candidates<kForward>(a);
    for (int r = 0; r < nb_.k; ++r) {
      const int b1 = out_a[r];
      const double g1 = g0 - d<kForward>(a, b1);
      if (g1 <= eps_) break;  // lists are sorted: later candidates are worse
      if (b1 == a1) continue;
      const int b = prev<kForward>(b1);
      const int off_b1 = offset<kForward>(a, b1);
      const double base = g1 + d<kForward>(b, b1);
      const int* out_b = candidates<kForward>(b);
      for (int s = 0; s < nb_.k; ++s) {
        const int c1 = out_b[s];
        const double g2 = base - d<kForward>(b, c1);
        if (g2 <= eps_) break;
        int off_c1 = offset<kForward>(a, c1);
        if (off_c1 == 0) off_c1 = n;  // c1 == a: c is the node before a
        if (off_c1 <= off_b1) continue;  // c must lie in [b1, a)
        const int c = prev<kForward>(c1);
        const double gain = g2 + d<kForward>(c, c1) - d<kForward>(c, a1);
        if (gain <= eps_) continue;
        // Real tails of the cut arcs: in the backward view the tail is the view's successor.
        if (kForward) swap_segments(a, b, c);
        else swap_segments(a1, b1, c1);
        for (int v : {a, a1, b, b1, c, c1}) activate(v);
        return true;
      }
    }
    return false;
  }

  // Reversal 2-opt: cut (x,x1), (y,y1) with y after x1, add x->y and x1->y1,
  // and run x1..y backwards. The reversed segment is re-priced exactly.
  double two_opt_gain(int x, int y) {
    const int x1 = tour_.next(x), y1 = tour_.next(y);
    return p_.at(x, x1) + p_.at(y, y1) - p_.at(x, y) - p_.at(x1, y1) - tour_.reversal_delta(x1, y);
  }

  // New arc a->b from a's successor list, or b->a from its predecessor list.
  bool two_opt_from(int a) {
    const int a1 = tour_.next(a), a0 = tour_.prev(a);
    const int* out = nb_.out.data() + static_cast<size_t>(a) * nb_.k;
    for (int r = 0; r < nb_.k; ++r) {
      const int b = out[r];
      if (p_.at(a, a1) - p_.at(a, b) <= eps_) break;
      if (two_opt_gain(a, b) > eps_) return apply_two_opt(a, b), true;
    }
    const int* in = nb_.in.data() + static_cast<size_t>(a) * nb_.k;
    for (int r = 0; r < nb_.k; ++r) {
      const int b = in[r];
      if (p_.at(a0, a) - p_.at(b, a) <= eps_) break;
      const int x = tour_.prev(b);  // cut (x,b), (a0,a); add x->a0, b->a
      if (x != a && two_opt_gain(x, a0) > eps_) return apply_two_opt(x, a0), true;
    }
    return false;
  }

  void apply_two_opt(int x, int y) {
    const int x1 = tour_.next(x), y1 = tour_.next(y);
    for (int v : {x, x1, y, y1}) activate(v);
    tour_.reverse(tour_.pos(x1), tour_.offset(x1, y) + 1);
  }

  // Cuts after the tails x, y, z (any order) and swaps two of the three
  // segments between them. Any adjacent pair gives the same cyclic tour, so
  // rewrite the shortest pair.
  void swap_segments(int x, int y, int z) {
    const int n = tour_.n();
    if (tour_.offset(x, y) > tour_.offset(x, z)) std::swap(y, z);
    // Segments: S1 = (x, y], S2 = (y, z], S3 = (z, x].
    const int tails[3] = {x, y, z};
    const int lens[3] = {tour_.offset(x, y), tour_.offset(y, z), n - tour_.offset(x, z)};
    int best = 0;  // swap S_best and S_best+1
    for (int i = 1; i < 3; ++i)
      if (lens[i] + lens[(i + 1) % 3] < lens[best] + lens[(best + 1) % 3]) best = i;
    const int start = tour_.pos(tails[best]) + 1;
    const int first = lens[best], second = lens[(best + 1) % 3];
    scratch_.clear();
    for (int q = start + first; q < start + first + second; ++q) scratch_.push_back(tour_.node_at(q));
    for (int q = start; q < start + first; ++q) scratch_.push_back(tour_.node_at(q));
    tour_.write(start, scratch_);
  }

  const AtspProblem& p_;
  const Neighbours& nb_;
  Tour& tour_;
  const double eps_;
  std::vector<int> queue_;  // ring buffer; each node at most once (queued_)
  std::vector<char> queued_;
  size_t head_ = 0, count_ = 0;
  std::vector<int> scratch_;
};

// Uniform in [0, 1) from the top 53 bits: exact, so identical everywhere.
double unit_interval(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double mean_abs_arc(const AtspProblem& p, const std::vector<int>& order) {
  double sum = 0.0;
  for (size_t i = 0; i < order.size(); ++i) sum += std::abs(p.at(order[i], order[(i + 1) % order.size()]));
  return sum / static_cast<double>(order.size());
}

// Gains below this are rounding noise: without it equal-cost moves could cycle.
double tolerance(const AtspProblem& p) {
  double scale = 1.0;
  for (int i = 0; i < p.n; ++i)
    for (int j = 0; j < p.n; ++j)
      if (i != j) scale = std::max(scale, std::abs(p.at(i, j)));
  return 1e-9 * scale;
}

}  // namespace

IlsResult iterated_local_search(const AtspProblem& p, const IlsParams& params) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const double eps = tolerance(p);
  const Neighbours nb = build_neighbours(p, params.neighbor_list_size);
  Tour tour(p, nearest_neighbour_tour(p));
  LocalSearch ls(p, nb, tour, eps);
  ls.activate_all();
  ls.run();

  IlsResult result;
  result.order = tour.order();
  double current = tour_cost(p, tour.order()), best = current;
  double uphill_scale = kUphillFraction * mean_abs_arc(p, result.order);
  Tour::Snapshot saved;
  std::mt19937_64 rng(params.seed);
  for (; result.kicks < params.kicks; ++result.kicks) {
    // The clock only ever stops the search; it never steers it.
    const double elapsed_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (elapsed_ms > params.time_budget_ms) {
      result.time_budget_hit = true;
      break;
    }
    tour.save(saved);
    ls.kick(rng);
    ls.run();
    const double cost = tour_cost(p, tour.order());
    const double loss = cost - current;
    if (loss < eps || loss < uphill_scale * unit_interval(rng)) {
      current = cost;
      if (cost < best - eps) {
        best = cost;
        result.order = tour.order();
        uphill_scale = kUphillFraction * mean_abs_arc(p, result.order);
      }
    } else {
      tour.restore(saved);
    }
  }
  return result;
}

}  // namespace oto::atsp::detail
