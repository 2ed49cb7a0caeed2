// The fewest rows for the track fit, chosen globally (fit_search.hpp). A shortest path over the
// fixes: the fixes are taken in time order, and from each one a row has reached, the maneuvers
// to the candidates ahead are tried from that row's state (where the simulation is, with its
// speed, climb rate and heading); each fix keeps the row reached with the fewest rows before
// it, and of those the one nearest the motion there. Where no candidate is reached, the longest
// maneuver (fit_walk) is taken, so the search always gets to the last fix. Long maneuvers are
// checked at some of their fixes while searching, and in full once chosen: one that fails is
// barred and the search run again.
#include "gyropanel/interop/fit_search.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <tuple>

#include "gyropanel/interop/fit_breaks.hpp"
#include "gyropanel/interop/fit_cancel.hpp"
#include "gyropanel/interop/fit_walk.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

// After this many searches that chose a maneuver its full check refused, every maneuver is
// checked in full.
constexpr int kMaxSampledSearches = 8;
// A row's state is weighed by where it is and by where its values take it in this time (s).
constexpr double kScoreHorizonS = 10.0;

struct Node {
  Knot knot;
  int rows = -1;  // rows from the first fix; -1: not reached
  int from = -1;  // the fix of the row before
  double score = 0;
  bool checked = true;  // its maneuver was checked at every fix
  int way = 0;
};

// The ways a maneuver's end row is taken (end_values): the motion's values at its end or its
// speed and climb averaged about it, corrected a little towards the track; or fitted to it.
struct Way {
  int index;
  Correction correction;
  bool averaged;
};
constexpr Way kWays[] = {{0, Correction::Damped, false}, {1, Correction::Damped, true}, {2, Correction::Fitted, false}};

using Edge = std::tuple<int, int, int>;  // from, to, way

class Search {
 public:
  Search(const FitInput& in, bool fitted)
      : in_(in),
        candidates_(break_candidates(in)),
        budget_(kAttemptsPerCandidate * long(candidates_.size())),
        ways_(fitted ? 3 : 2) {}

  std::vector<Knot> run() {
    if (in_.fixes.size() > kMaxSearchFixes) return {};
    for (int search = 0;; ++search) {
      sampled_ = search < kMaxSampledSearches;
      walk();
      std::vector<int> path = backtrack();
      if (attempts_ > budget_) return {};
      if (all_hold(path)) {
        std::vector<Knot> knots;
        for (const int f : path) knots.push_back(nodes_[std::size_t(f)].knot);
        return knots;
      }
    }
  }

 private:
  void walk() {
    nodes_.assign(in_.fixes.size(), Node{});
    Node& start = nodes_[0];
    start.knot = start_knot(in_);
    start.rows = 0;
    for (int i = 0; i + 1 < int(in_.fixes.size()) && attempts_ <= budget_; ++i)
      if (nodes_[std::size_t(i)].rows >= 0) {
        throw_if_cancelled();  // the window's import stopped (fit_cancel.hpp)
        expand(i);
      }
  }

  void expand(int i) {
    const Knot a = nodes_[std::size_t(i)].knot;
    const auto first = std::upper_bound(candidates_.begin(), candidates_.end(), i) - candidates_.begin();
    const std::ptrdiff_t end = std::min<std::ptrdiff_t>(std::ptrdiff_t(candidates_.size()), first + kSearchWindow);
    int misses = 0;
    bool reached = false;
    for (std::ptrdiff_t c = first; c < end && misses < kSearchMisses; ++c) {
      const int j = candidates_[std::size_t(c)];
      const int stride = sampled_ ? std::max(1, (j - i) / kSampledFixes) : 1;
      bool hit = false;
      // The averaged way's attempt is the first's where the maneuver is too short for a mean.
      std::optional<Attempt> first_way;
      const bool averaged_differs_here = averaged_differs(in_, a, j);
      for (int w = 0; w < ways_; ++w) {
        const Way& way = kWays[w];
        if (barred_.count(Edge{i, j, way.index})) continue;
        const bool same = way.averaged && !averaged_differs_here && first_way;
        const Attempt t = same ? *first_way : attempt_to(in_, a, j, way.correction, way.averaged, stride);
        if (w == 0) first_way = t;
        ++attempts_;
        if (!t.within) continue;
        hit = true;
        offer(i, t.end, stride == 1, way.index);
      }
      misses = hit ? 0 : misses + 1;
      reached = reached || hit;
    }
    if (!reached) {
      int length_hint = 2;
      offer(i, longest_maneuver(in_, a, false, length_hint), true, 0);
    }
  }

  void offer(int from, const Knot& end, bool checked, int way) {
    Node& to = nodes_[std::size_t(end.fix)];
    const int rows = nodes_[std::size_t(from)].rows + 1;
    const double s = score(end);
    if (to.rows >= 0 && (rows > to.rows || (rows == to.rows && s >= to.score))) return;
    to = Node{end, rows, from, s, checked, way};
  }

  // How far the row's state is from the motion at its fix, in tolerances (squared): where it
  // is, and where its speed, heading and climb rate take it in kScoreHorizonS against where
  // the motion's do.
  double score(const Knot& k) const {
    const std::size_t f = std::size_t(k.fix);
    const Vec3 d = k.position_m - in_.motion.position_m[f];
    const double heading_rad = units::deg_to_rad(k.values.heading_deg);
    const double dn = k.values.v_hor_mps * std::cos(heading_rad) - in_.motion.v_north_mps[f];
    const double de = k.values.v_hor_mps * std::sin(heading_rad) - in_.motion.v_east_mps[f];
    const double dz = k.values.v_vert_mps - in_.motion.v_vert_mps[f];
    const double h = std::max(in_.tolerance.horizontal_m, 1e-6), v = std::max(in_.tolerance.vertical_m, 1e-6);
    const double t = kScoreHorizonS;
    return (d.x * d.x + d.y * d.y + t * t * (dn * dn + de * de)) / (h * h) + (d.z * d.z + t * t * dz * dz) / (v * v);
  }

  std::vector<int> backtrack() const {
    std::vector<int> path;
    for (int f = int(in_.fixes.size()) - 1; f >= 0; f = nodes_[std::size_t(f)].from) path.push_back(f);
    std::reverse(path.begin(), path.end());
    return path;
  }

  // The full check of the path's maneuvers checked only in part: false (and each one that
  // fails barred) when one does not hold.
  bool all_hold(const std::vector<int>& path) {
    bool hold = true;
    for (std::size_t k = 1; k < path.size(); ++k) {
      const Node& b = nodes_[std::size_t(path[k])];
      if (b.checked) continue;
      const Knot& a = nodes_[std::size_t(b.from)].knot;
      if (within_tolerance(in_, a, b.knot.fix, segment_between(a.values, b.knot.values, b.knot.t_s - a.t_s))) continue;
      barred_.insert(Edge{b.from, b.knot.fix, b.way});
      hold = false;
    }
    return hold;
  }

  const FitInput& in_;
  std::vector<int> candidates_;
  std::vector<Node> nodes_;
  long attempts_ = 0, budget_;
  std::set<Edge> barred_;
  int ways_;  // of kWays
  bool sampled_ = true;
};

}  // namespace

std::vector<Knot> search_rows(const FitInput& in, bool fitted) { return Search(in, fitted).run(); }

}  // namespace gyropanel::interop::fit
