// find_regrasp_path (plan/src/regrasp_path.h) against an independent breadth-first search
// over the same grasps, on random problems whose force closure is a table, and on the
// ellipse with the real force-closure test, where fingers must step aside for each other.
#include "regrasp_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <random>
#include <set>

#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench.h"

namespace fingergait::plan {
namespace {

using Grasp = std::vector<int>;

// The fewest gaits by breadth-first search, and the best margin among the paths of that
// length (the largest least hold), by dynamic programming over the BFS layers.
struct Reference {
  int gaits = -1;  // -1: unreachable
  double margin = 0.0;
};

Reference breadth_first(const RegraspPathProblem& p) {
  const auto eps = [&](const Grasp& g) { return p.epsilon(g); };
  std::map<Grasp, double> layer{{p.from, std::numeric_limits<double>::infinity()}};
  std::set<Grasp> seen{p.from};
  for (int depth = 0; depth <= p.max_gaits; ++depth) {
    if (auto it = layer.find(p.to); it != layer.end()) return {depth, it->second};
    std::map<Grasp, double> next;
    for (const auto& [g, margin] : layer) {
      for (std::size_t f = 0; f < g.size(); ++f) {
        double hold = std::numeric_limits<double>::infinity();
        if (g[f] != kParked) {
          Grasp without = g;
          without[f] = kParked;
          hold = eps(without);
          if (hold < p.target || hold <= 0.0) continue;
        }
        for (int s = kParked; s < static_cast<int>(p.spots[f].size()); ++s) {
          if (s == g[f]) continue;
          if (p.allowed && !p.allowed(g, static_cast<int>(f), s)) continue;
          Grasp h = g;
          h[f] = s;
          if (seen.count(h) != 0) continue;
          double& best = next.try_emplace(h, -1.0).first->second;
          best = std::max(best, std::min(margin, hold));
        }
      }
    }
    for (const auto& [g, m] : next) seen.insert(g);
    layer = std::move(next);
    if (layer.empty()) break;
  }
  return {};
}

// Replays a path: every move legal, every lift leaving a hold of ε ≥ target, ending at `to`;
// returns the least hold.
double replay(const RegraspPathProblem& p, const RegraspPath& path) {
  Grasp g = p.from;
  double margin = std::numeric_limits<double>::infinity();
  for (const RegraspMove& m : path.moves) {
    const auto f = static_cast<std::size_t>(m.finger);
    EXPECT_NE(g[f], m.spot);
    if (p.allowed) {
      EXPECT_TRUE(p.allowed(g, m.finger, m.spot));
    }
    if (g[f] != kParked) {
      Grasp without = g;
      without[f] = kParked;
      const double hold = p.epsilon(without);
      EXPECT_GE(hold, p.target);
      EXPECT_GT(hold, 0.0);
      margin = std::min(margin, hold);
    }
    g[f] = m.spot;
  }
  EXPECT_EQ(g, p.to);
  return margin;
}

// The A* of regrasp_path.h as its header states it, one entry a move: estimate, then the
// larger margin, then the order the moves were found in (each grasp's fingers in turn, each
// finger's spots from kParked up); a move judged (allowed, closed) when taken. The search
// itself stands for the moves of a finger to other spots than its goal's by one entry;
// the path and the grasps expanded must be the same.
std::optional<RegraspPath> one_entry_a_move(const RegraspPathProblem& p) {
  struct Entry {
    int f, g;
    double margin;
    long order;
    Grasp from;
    RegraspMove move;
    std::vector<RegraspMove> path;
  };
  const auto later = [](const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f > b.f;
    if (a.margin != b.margin) return a.margin < b.margin;
    return a.order > b.order;
  };
  const auto misplaced = [&](const Grasp& g) {
    int n = 0;
    for (std::size_t i = 0; i < g.size(); ++i) n += g[i] != p.to[i] ? 1 : 0;
    return n;
  };
  std::vector<Entry> open;
  long order = 0, expansions = 0;
  open.push_back({misplaced(p.from),
                  0,
                  std::numeric_limits<double>::infinity(),
                  order++,
                  p.from,
                  {-1, kParked},
                  {}});
  std::set<Grasp> closed;
  while (!open.empty() && expansions < p.max_expansions) {
    std::pop_heap(open.begin(), open.end(), later);
    Entry e = std::move(open.back());
    open.pop_back();
    Grasp g = e.from;
    if (e.move.finger >= 0) {
      if (p.allowed && !p.allowed(g, e.move.finger, e.move.spot)) continue;
      g[static_cast<std::size_t>(e.move.finger)] = e.move.spot;
      e.path.push_back(e.move);
    }
    if (!closed.insert(g).second) continue;
    ++expansions;
    if (g == p.to) return RegraspPath{e.path, e.margin, expansions};
    if (e.g >= p.max_gaits) continue;
    for (std::size_t f = 0; f < g.size(); ++f) {
      double hold = std::numeric_limits<double>::infinity();
      if (g[f] != kParked) {
        Grasp without = g;
        without[f] = kParked;
        hold = p.epsilon(without);
        if (hold < p.target || hold <= 0.0) continue;
      }
      for (int s = kParked; s < static_cast<int>(p.spots[f].size()); ++s) {
        if (s == g[f]) continue;
        Grasp h = g;
        h[f] = s;
        open.push_back({e.g + 1 + misplaced(h),
                        e.g + 1,
                        std::min(e.margin, hold),
                        order++,
                        g,
                        {static_cast<int>(f), s},
                        e.path});
        std::push_heap(open.begin(), open.end(), later);
      }
    }
  }
  return std::nullopt;
}

// The same moves, margin and grasps expanded.
void expect_same_path(const RegraspPath& expected, const RegraspPath& actual, int trial) {
  ASSERT_EQ(expected.moves.size(), actual.moves.size()) << "trial " << trial;
  for (std::size_t k = 0; k < actual.moves.size(); ++k) {
    EXPECT_EQ(expected.moves[k].finger, actual.moves[k].finger) << "trial " << trial;
    EXPECT_EQ(expected.moves[k].spot, actual.moves[k].spot) << "trial " << trial;
  }
  EXPECT_EQ(expected.margin, actual.margin) << "trial " << trial;
  EXPECT_EQ(expected.expansions, actual.expansions) << "trial " << trial;
}

// A random problem of three or four fingers of `least_spots` to least_spots + 2 spots each
// whose force closure is a table (`table`, filled as it is asked), zero (not force-closure)
// for most grasps of fewer than three fingers, two spots of different fingers that may not
// be taken at once (tips that would overlap), and a random target.
void random_problem(std::mt19937& rng, int least_spots, std::map<Grasp, double>& table,
                    RegraspPathProblem& p) {
  const int nf = 3 + static_cast<int>(rng() % 2);
  p.spots.resize(static_cast<std::size_t>(nf));
  for (auto& s : p.spots) s.assign(static_cast<std::size_t>(least_spots) + rng() % 3, 0.0);
  p.epsilon = [&table, &rng](const Grasp& g) {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    auto [it, fresh] = table.try_emplace(g, 0.0);
    if (fresh) {
      const int down =
          static_cast<int>(std::count_if(g.begin(), g.end(), [](int s) { return s != kParked; }));
      const double chance = down >= 3 ? 0.8 : down == 2 ? 0.3 : 0.0;
      it->second = uni(rng) < chance ? uni(rng) : 0.0;
    }
    return it->second;
  };
  p.from.resize(static_cast<std::size_t>(nf));
  p.to.resize(static_cast<std::size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const int n = static_cast<int>(p.spots[static_cast<std::size_t>(f)].size());
    p.from[static_cast<std::size_t>(f)] = static_cast<int>(rng() % (n + 1)) - 1;
    p.to[static_cast<std::size_t>(f)] = static_cast<int>(rng() % (n + 1)) - 1;
  }
  const int a = static_cast<int>(rng() % 2), b = 2;
  p.allowed = [a, b](const Grasp& g, int f, int s) {
    if (f == a && s == 0 && g[static_cast<std::size_t>(b)] == 1) return false;
    if (f == b && s == 1 && g[static_cast<std::size_t>(a)] == 0) return false;
    return true;
  };
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  p.target = 0.1 * uni(rng);
  p.max_gaits = 6;
  p.max_expansions = 1000000;
}

TEST(FindRegraspPath, MatchesBreadthFirstSearchOnRandomProblems) {
  std::mt19937 rng(7);
  int found = 0, none = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RegraspPathProblem p;
    std::map<Grasp, double> table;
    random_problem(rng, 2, table, p);
    const Reference ref = breadth_first(p);
    const std::optional<RegraspPath> path = find_regrasp_path(p);
    ASSERT_EQ(path.has_value(), ref.gaits >= 0) << "trial " << trial;
    if (!path) {
      ++none;
      continue;
    }
    ++found;
    EXPECT_EQ(static_cast<int>(path->moves.size()), ref.gaits) << "trial " << trial;
    const double margin = replay(p, *path);
    EXPECT_EQ(margin, path->margin) << "trial " << trial;
    // A* takes the larger margin among entries of equal estimate: never worse than half
    // the best margin of the shortest paths would be a weak claim; it must be the margin
    // of some shortest path, at most the best one.
    EXPECT_LE(path->margin, ref.margin) << "trial " << trial;
    // And it is the path the search as its header states it takes, found after as many
    // grasps.
    const std::optional<RegraspPath> stated = one_entry_a_move(p);
    ASSERT_TRUE(stated.has_value()) << "trial " << trial;
    expect_same_path(*stated, *path, trial);
  }
  // Both outcomes occur, so neither branch is vacuous.
  EXPECT_GT(found, 50);
  EXPECT_GT(none, 20);
}

// Under limits — few grasps to expand, few gaits, fingers with no spot at all — the search
// gives up, or finds, exactly where the search written one entry a move does.
TEST(FindRegraspPath, MatchesTheSearchOneEntryAMoveUnderItsLimits) {
  std::mt19937 rng(11);
  int found = 0, none = 0, fewer_taken = 0;
  for (int trial = 0; trial < 600; ++trial) {
    RegraspPathProblem p;
    std::map<Grasp, double> table;
    random_problem(rng, 0, table, p);
    p.max_expansions = std::array<long, 4>{3, 10, 40, 200}[static_cast<std::size_t>(trial % 4)];
    p.max_gaits = 2 + trial % 5;
    // The moves each search takes (asks about): the search leaves out those past max_gaits,
    // which the search as stated takes once all within them are taken, before it gives up.
    long taken = 0;
    const auto allowed = p.allowed;
    p.allowed = [&](const Grasp& g, int f, int s) {
      ++taken;
      return allowed(g, f, s);
    };
    const std::optional<RegraspPath> path = find_regrasp_path(p);
    const long taken_by_search = std::exchange(taken, 0);
    const std::optional<RegraspPath> stated = one_entry_a_move(p);
    if (stated) {
      EXPECT_EQ(taken_by_search, taken) << "trial " << trial;
    } else {
      EXPECT_LE(taken_by_search, taken) << "trial " << trial;
    }
    fewer_taken += taken_by_search < taken ? 1 : 0;
    ASSERT_EQ(path.has_value(), stated.has_value()) << "trial " << trial;
    if (!path) {
      ++none;
      continue;
    }
    ++found;
    expect_same_path(*stated, *path, trial);
  }
  EXPECT_GT(found, 100);
  EXPECT_GT(none, 100);
  EXPECT_GT(fewer_taken, 50);
  std::printf("%d searches took fewer moves\n", fewer_taken);
}

TEST(FindRegraspPath, FingersStepAsideOnAnEllipse) {
  // Three fingers on the ellipse (4 cos u, 2.5 sin u), μ = 0.6: finger 0 holds the top,
  // finger 1 the bottom, and finger 2 is to take finger 1's place, finger 1 to leave. Two
  // fingers hold alone only nearly antipodal, and no finger may land on a contact another
  // holds: finger 2 is put down beside finger 1, finger 1 steps to the other side, finger 2
  // takes the bottom and finger 1 is lifted — four gaits, none fewer.
  const auto curve = make_ellipse(4, 2.5);
  const double mu = 0.6;
  RegraspPathProblem p;
  const std::vector<double> grid = [] {
    std::vector<double> u;
    for (int k = 0; k < 48; ++k) u.push_back(2 * M_PI * k / 48);
    return u;
  }();
  p.spots.assign(3, grid);
  const auto index_of = [&](double u) {
    return static_cast<int>(std::lround(u / (2 * M_PI) * 48)) % 48;
  };
  p.from = {index_of(M_PI / 2), index_of(3 * M_PI / 2), kParked};
  p.to = {index_of(M_PI / 2), kParked, index_of(3 * M_PI / 2)};
  const auto u_of = [&](const Grasp& g) {
    std::vector<double> u;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (g[i] != kParked) u.push_back(grid[static_cast<std::size_t>(g[i])]);
    return u;
  };
  p.epsilon = [&](const Grasp& g) {
    const std::vector<double> u = u_of(g);
    if (u.size() < 2) return 0.0;
    const std::vector<Wrench> w = grasp_map(*curve, u, mu);
    return force_closure(w) ? epsilon_l1(w, curve->max_radius()) : 0.0;
  };
  // Tips of radius 0.7 apart by 0.05 at least.
  p.allowed = [&](const Grasp& g, int f, int s) {
    if (s == kParked) return true;
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (static_cast<int>(i) == f || g[i] == kParked) continue;
      if ((curve->point(grid[static_cast<std::size_t>(s)]) -
           curve->point(grid[static_cast<std::size_t>(g[i])]))
              .norm() < 1.45)
        return false;
    }
    return true;
  };
  p.target = 0.0;
  p.max_gaits = 6;
  p.max_expansions = 1000000;
  const std::optional<RegraspPath> path = find_regrasp_path(p);
  const Reference ref = breadth_first(p);
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(static_cast<int>(path->moves.size()), ref.gaits);
  EXPECT_EQ(path->moves.size(), 4u);
  EXPECT_GT(replay(p, *path), 0.0);
}

}  // namespace
}  // namespace fingergait::plan
