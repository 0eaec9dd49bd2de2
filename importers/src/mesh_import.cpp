// The import pipeline (docs/import.md): weld, split into connected pieces, then per piece its hull,
// an exact convex decomposition, or slabs around planar patches; finally the coverage check.

#include "vleader/importers/mesh_import.hpp"

#include "map_yaml.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "convex_geometry.hpp"
#include "triangle_soup.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/scene/obstacle_geometry.hpp"
#include "vleader/scene/polygon.hpp"

namespace vleader {

using importers_detail::Polytope;
using importers_detail::TriangleSoup;

const char* toString(PieceKind kind) {
  switch (kind) {
    case PieceKind::Hull:
      return "hull";
    case PieceKind::Decomposition:
      return "decomposition";
    case PieceKind::Slabs:
      return "slabs";
    case PieceKind::Skipped:
      return "skipped";
  }
  return "?";
}

std::string ImportOptions::validate() const {
  auto finite_pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (up_axis != 'a' && up_axis != 'y' && up_axis != 'z') return "up axis must be y, z or auto";
  if (!finite_pos(scale)) return "scale must be a finite number > 0";
  if (!finite_pos(convex_tolerance)) return "tolerance must be a finite number > 0";
  if (!finite_pos(slab_thickness)) return "slab thickness must be a finite number > 0";
  if (!std::isfinite(min_piece_size) || min_piece_size < 0.0) return "minimum piece size must be >= 0";
  if (!std::isfinite(nef_time_limit) || nef_time_limit < 0.0) return "Nef time limit must be >= 0";
  if (!(time_limit > 0.0) || time_limit > 1e5) return "time limit must be > 0 and at most 100000 s";
  if (max_triangles < 1 || max_triangles > 100000000) return "maximum triangles must be 1 to 100000000";
  return {};
}

namespace {

constexpr double kMaxExtent = 10000.0;  // [m] larger is a unit mistake, not a building

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The Nef budget counts this thread's CPU time, not wall time, so a loaded machine does not
// change which pieces get decomposed (and so the map file).
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

std::string fmt(double v, int precision = 3) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

// The whole-import CPU budget (ImportOptions::time_limit, docs/import.md "Budgets"). Every loop
// whose cost grows with the mesh charges its work (about one unit per triangle or point visited);
// the thread's CPU clock is read once per kClockEvery units, so the check costs nothing measurable
// and a stage overruns the budget by well under a second.
class CpuBudget {
 public:
  CpuBudget(double limit, std::string file) : limit_(limit), start_(threadCpuSeconds()), file_(std::move(file)) {}
  void charge(std::size_t work, const char* stage) {
    pending_ += work;
    if (pending_ < kClockEvery) return;
    pending_ = 0;
    if (threadCpuSeconds() - start_ <= limit_) return;
    throw InputError({file_, "", 0, 0}, "the import used up its CPU-time budget of " + fmt(limit_) +
                                            " s (--time-limit) while " + stage +
                                            ": simplify or split the mesh, or raise --time-limit");
  }

 private:
  static constexpr std::size_t kClockEvery = 1 << 18;
  double limit_, start_;
  std::string file_;
  std::size_t pending_ = 0;
};

// Charges `work` when there is a budget (the exposed coverage check runs without one).
void charge(CpuBudget* budget, std::size_t work, const char* stage) {
  if (budget) budget->charge(work, stage);
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return std::size_t(k.x * 73856093) ^ std::size_t(k.y * 19349663) ^ std::size_t(k.z * 83492791);
  }
};

// Merges vertices closer than eps (CAD exports duplicate them per normal/UV), drops triangles
// that collapse or have no area, and drops duplicates (double-sided faces would otherwise make
// an open wall look closed).
TriangleSoup weld(const TriangleSoup& in, double eps, std::size_t& degenerate, CpuBudget& budget) {
  TriangleSoup out;
  std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
  std::vector<int> remap(in.vertices.size(), -1);
  auto cell = [&](const Eigen::Vector3d& p) {
    return CellKey{int64_t(std::floor(p.x() / eps)), int64_t(std::floor(p.y() / eps)),
                   int64_t(std::floor(p.z() / eps))};
  };
  for (std::size_t i = 0; i < in.vertices.size(); ++i) {
    budget.charge(1, "welding vertices");
    const Eigen::Vector3d& p = in.vertices[i];
    const CellKey c = cell(p);
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((out.vertices[j] - p).squaredNorm() <= eps * eps) {
              found = j;
              break;
            }
        }
    if (found < 0) {
      found = int(out.vertices.size());
      out.vertices.push_back(p);
      grid[c].push_back(found);
    }
    remap[i] = found;
  }
  std::unordered_map<CellKey, int, CellHash> seen;  // sorted vertex triple -> triangle
  for (const auto& t : in.triangles) {
    std::array<int, 3> w{remap[t[0]], remap[t[1]], remap[t[2]]};
    const Eigen::Vector3d &a = out.vertices[w[0]], &b = out.vertices[w[1]], &c = out.vertices[w[2]];
    const double scale2 = std::max({(b - a).squaredNorm(), (c - a).squaredNorm(), 1e-30});
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2] || (b - a).cross(c - a).norm() <= 1e-9 * scale2) {
      ++degenerate;
      continue;
    }
    std::array<int, 3> s = w;
    std::sort(s.begin(), s.end());
    if (!seen.emplace(CellKey{s[0], s[1], s[2]}, 1).second) continue;
    out.triangles.push_back(w);
  }
  return out;
}

struct Piece {
  TriangleSoup soup;
  Eigen::Vector3d min, max;
};

std::vector<Piece> connectedPieces(const TriangleSoup& mesh) {
  UnionFind uf(int(mesh.vertices.size()));
  for (const auto& t : mesh.triangles) {
    uf.unite(t[0], t[1]);
    uf.unite(t[1], t[2]);
  }
  std::map<int, int> piece_of_root;  // ordered: piece numbering follows the file's order
  std::vector<Piece> pieces;
  std::vector<std::unordered_map<int, int>> local;
  for (const auto& t : mesh.triangles) {
    const int root = uf.find(t[0]);
    auto [it, fresh] = piece_of_root.emplace(root, int(pieces.size()));
    if (fresh) {
      pieces.emplace_back();
      local.emplace_back();
    }
    Piece& p = pieces[it->second];
    auto& idx = local[it->second];
    std::array<int, 3> lt{};
    for (int k = 0; k < 3; ++k) {
      auto [li, nv] = idx.emplace(t[k], int(p.soup.vertices.size()));
      if (nv) p.soup.vertices.push_back(mesh.vertices[t[k]]);
      lt[k] = li->second;
    }
    p.soup.triangles.push_back(lt);
  }
  for (auto& p : pieces) {
    p.min = p.max = p.soup.vertices[0];
    for (const auto& v : p.soup.vertices) {
      p.min = p.min.cwiseMin(v);
      p.max = p.max.cwiseMax(v);
    }
  }
  return pieces;
}

uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

/// Triangles adjacent across each edge.
std::unordered_map<uint64_t, std::vector<int>> edgeMap(const TriangleSoup& s) {
  std::unordered_map<uint64_t, std::vector<int>> edges;
  for (int i = 0; i < int(s.triangles.size()); ++i) {
    const auto& t = s.triangles[i];
    for (int k = 0; k < 3; ++k) edges[edgeKey(t[k], t[(k + 1) % 3])].push_back(i);
  }
  return edges;
}

bool isClosed(const std::unordered_map<uint64_t, std::vector<int>>& edges) {
  for (const auto& [key, tris] : edges)
    if (tris.size() != 2) return false;
  return true;
}

double distanceToSurface(const Eigen::Vector3d& p, const TriangleSoup& s, double stop_below) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d q =
        importers_detail::closestPointOnTriangle(p, s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]);
    best = std::min(best, (q - p).squaredNorm());
    if (best <= stop_below * stop_below) break;
  }
  return std::sqrt(best);
}

// "Nearly convex": every sampled point of the hull's boundary is within `tol` of the piece's
// surface, i.e. the hull adds no more than `tol` of space the piece does not bound. A box
// missing its bottom face passes (thin walls often do in CAD); an L passes only if it is thin.
bool nearlyConvex(const Polytope& hull, const TriangleSoup& piece, double tol, CpuBudget& budget) {
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d &a = hull.vertices[t[0]], &b = hull.vertices[t[1]], &c = hull.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::clamp(int(std::ceil(longest / (2.0 * tol))), 2, 12);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double u = double(i) / n, v = double(j) / n;
        const Eigen::Vector3d p = a + u * (b - a) + v * (c - a);
        budget.charge(piece.triangles.size(), "testing a piece for convexity");
        if (distanceToSurface(p, piece, tol) > tol) return false;
      }
  }
  return true;
}

Obstacle makeObstacle(const std::string& name, const Polytope& hull) {
  Obstacle o;
  o.name = name;
  o.shape = ObstacleShape::Convex;
  o.points = hull.vertices;
  // CGAL's hull lists vertices in no fixed order; sorted, the same mesh gives the same map file.
  std::sort(o.points.begin(), o.points.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return o;
}

// ---------------------------------------------------------------------------------------------
// Planar patches and slabs

Eigen::Vector3d triNormal(const TriangleSoup& s, const std::array<int, 3>& t, double* area = nullptr) {
  const Eigen::Vector3d n = (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]);
  if (area) *area = 0.5 * n.norm();
  return n.normalized();
}

struct Patch {
  std::vector<int> triangles;
  Eigen::Vector3d normal;
  double area = 0.0;
};

// Region growing across shared edges: same plane (normal within ~5 degrees, vertices within
// tol/2 of the seed plane) and the patch stays convex in its plane (its 2D hull adds < 2 % of
// area), so a wall around a door opening becomes several slabs and the door stays open.
std::vector<Patch> planarPatches(const TriangleSoup& s, double tol, CpuBudget& budget) {
  const int nt = int(s.triangles.size());
  std::vector<Eigen::Vector3d> normals(nt);
  std::vector<double> areas(nt);
  for (int i = 0; i < nt; ++i) normals[i] = triNormal(s, s.triangles[i], &areas[i]);
  const auto edges = edgeMap(s);
  std::vector<int> order(nt);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return areas[a] > areas[b]; });
  std::vector<bool> used(nt, false);
  std::vector<Patch> patches;
  for (int seed : order) {
    if (used[seed]) continue;
    Patch patch;
    const Eigen::Vector3d n = normals[seed];
    const double d = n.dot(s.vertices[s.triangles[seed][0]]);
    // In-plane basis for the 2D convexity test.
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    std::vector<Eigen::Vector2d> pts2;
    auto add_points = [&](int t, std::vector<Eigen::Vector2d>& into) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& p = s.vertices[s.triangles[t][k]];
        into.emplace_back(e1.dot(p), e2.dot(p));
      }
    };
    std::vector<int> queue{seed};
    used[seed] = true;
    patch.triangles.push_back(seed);
    patch.area = areas[seed];
    add_points(seed, pts2);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const auto& t = s.triangles[queue[q]];
      for (int k = 0; k < 3; ++k) {
        const auto it = edges.find(edgeKey(t[k], t[(k + 1) % 3]));
        for (int nb : it->second) {
          if (used[nb] || std::abs(normals[nb].dot(n)) < 0.996) continue;
          bool on_plane = true;
          for (int m = 0; m < 3; ++m)
            if (std::abs(n.dot(s.vertices[s.triangles[nb][m]]) - d) > 0.5 * tol) on_plane = false;
          if (!on_plane) continue;
          budget.charge(pts2.size() + 1, "growing planar patches");
          std::vector<Eigen::Vector2d> trial = pts2;
          add_points(nb, trial);
          const double union_area = patch.area + areas[nb];
          if (polygonArea(convexHull2d(trial)) - union_area > 0.02 * union_area + 1e-12) continue;
          used[nb] = true;
          pts2 = std::move(trial);
          patch.triangles.push_back(nb);
          patch.area = union_area;
          queue.push_back(nb);
        }
      }
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int t : patch.triangles)
      sum += areas[t] * (normals[t].dot(n) >= 0 ? normals[t] : Eigen::Vector3d(-normals[t]));
    patch.normal = sum.norm() > 0 ? Eigen::Vector3d(sum.normalized()) : n;
    patches.push_back(std::move(patch));
  }
  return patches;
}

// Greedy pairwise merge of touching convex parts whose union is (nearly) convex: the hull of
// the pair may add at most min(rel * their volume, cap) of volume. Nef decompositions split at
// every reflex edge and region growing stops at T-junctions, so both leave many parts that
// together are still convex; fewer obstacles make distance queries cheaper.
void mergeConvex(std::vector<Polytope>& parts, double rel, double cap, CpuBudget& budget) {
  std::vector<bool> alive(parts.size(), true);
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (!alive[i]) continue;
      for (std::size_t j = i + 1; j < parts.size(); ++j) {
        if (!alive[j]) continue;
        budget.charge(1, "merging convex parts");
        const Polytope &a = parts[i], &b = parts[j];
        if ((a.min.array() > b.max.array() + 1e-6).any() || (b.min.array() > a.max.array() + 1e-6).any())
          continue;
        std::vector<Eigen::Vector3d> pts = a.vertices;
        budget.charge(a.vertices.size() + b.vertices.size(), "merging convex parts");
        pts.insert(pts.end(), b.vertices.begin(), b.vertices.end());
        auto h = importers_detail::convexHull(pts, 1e-9);
        const double sum = a.volume + b.volume;
        if (!h || h->volume - sum > std::min(rel * sum, cap) + 1e-12) continue;
        parts[i] = std::move(*h);
        alive[j] = false;
        changed = true;
      }
    }
  }
  std::vector<Polytope> out;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (alive[i]) out.push_back(std::move(parts[i]));
  parts = std::move(out);
}

struct MapFrame {
  Eigen::Vector3d min, max;
};

// A floor or ceiling: horizontal and spanning at least half of the map in both x and y.
bool spansMap(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const MapFrame& map) {
  const Eigen::Vector3d ext = map.max - map.min;
  return (hi.x() - lo.x()) >= 0.5 * ext.x() && (hi.y() - lo.y()) >= 0.5 * ext.y();
}

struct Builder {
  const ImportOptions& opt;
  MapFrame map;
  ImportResult& result;
  std::vector<Polytope> hulls;                       // parallel to result.obstacles
  std::vector<std::array<Eigen::Vector3d, 3>> kept;  // triangles the coverage check samples
  double nef_seconds = 0.0;
  CpuBudget& budget;

  void add(const std::string& name, Polytope h) {
    result.obstacles.push_back(makeObstacle(name, h));
    hulls.push_back(std::move(h));
  }
  void keep(const TriangleSoup& s, const std::array<int, 3>& t) {
    kept.push_back({s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]});
  }
  static double flatTol(const std::vector<Eigen::Vector3d>& pts) {
    Eigen::Vector3d lo = pts[0], hi = pts[0];
    for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    return std::max(1e-9, 1e-5 * (hi - lo).norm());
  }

  /// Slabs for the planar patches of a piece; returns the number of slabs made.
  std::size_t slabs(const TriangleSoup& s, int piece_index, PieceReport& report) {
    std::size_t made = 0;
    std::vector<Polytope> made_slabs;
    const auto patches = planarPatches(s, opt.convex_tolerance, budget);
    for (const auto& patch : patches) {
      std::vector<int> verts;
      for (int t : patch.triangles)
        for (int k = 0; k < 3; ++k) verts.push_back(s.triangles[t][k]);
      std::sort(verts.begin(), verts.end());
      verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
      Eigen::Vector3d lo = s.vertices[verts[0]], hi = lo;
      for (int v : verts) lo = lo.cwiseMin(s.vertices[v]), hi = hi.cwiseMax(s.vertices[v]);
      if (opt.drop_floor_ceiling && std::abs(patch.normal.z()) > 0.99 && spansMap(lo, hi, map)) {
        ++result.dropped_floor_patches;
        result.skipped_triangles += patch.triangles.size();
        continue;
      }
      std::vector<Eigen::Vector3d> pts;
      const Eigen::Vector3d off = 0.5 * opt.slab_thickness * patch.normal;
      for (int v : verts) {
        pts.push_back(s.vertices[v] + off);
        pts.push_back(s.vertices[v] - off);
      }
      auto h = importers_detail::convexHull(pts, 1e-9);
      for (int t : patch.triangles) keep(s, s.triangles[t]);
      if (!h) {
        result.warnings.push_back("piece_" + std::to_string(piece_index) + ": a planar patch gave no slab");
        continue;
      }
      made_slabs.push_back(std::move(*h));
    }
    // A merge may fill at most 0.1 m2 of slab area: less than any door or window.
    mergeConvex(made_slabs, 0.02, 0.1 * opt.slab_thickness, budget);
    for (auto& h : made_slabs)
      add("piece_" + std::to_string(piece_index) + "_" + std::to_string(report.obstacles + made++),
          std::move(h));
    return made;
  }

  // A closed non-convex piece as convex parts by CGAL's Nef decomposition, within the face and
  // time budgets; true when it was decomposed (the piece reported), else `why` not.
  bool decompose(const TriangleSoup& s, int index, PieceReport& r, std::string& why) {
    if (s.triangles.size() > opt.nef_max_faces) {
      why = std::to_string(s.triangles.size()) + " triangles exceed the Nef limit of " +
            std::to_string(opt.nef_max_faces);
      return false;
    }
    if (nef_seconds >= opt.nef_time_limit) {
      why = "Nef time budget of " + fmt(opt.nef_time_limit) + " s used up";
      return false;
    }
    const double t0 = threadCpuSeconds();
    const auto dec = importers_detail::decomposeClosedPiece(s);
    nef_seconds += threadCpuSeconds() - t0;
    result.nef_seconds = nef_seconds;
    if (!dec.ok) {
      why = dec.error;
      return false;
    }
    std::vector<Polytope> parts;
    for (const auto& pts : dec.parts)
      if (auto h = importers_detail::convexHull(pts, flatTol(pts))) parts.push_back(std::move(*h));
    // Parts of an exact decomposition are interior-disjoint: merge only exactly convex unions.
    const std::size_t slivers = dec.parts.size() - parts.size();
    mergeConvex(parts, 1e-6, 1e-6, budget);
    if (parts.empty()) {
      why = "decomposition gave only flat parts";
      return false;
    }
    r.kind = PieceKind::Decomposition;
    // Slivers (volume < 1e-8 diag^3) lie along the other parts' faces; the coverage check
    // confirms nothing of the surface was lost with them.
    if (slivers > 0) r.note = std::to_string(slivers) + " sliver parts dropped";
    for (auto& h : parts) add("piece_" + std::to_string(index) + "_" + std::to_string(r.obstacles++), std::move(h));
    for (const auto& t : s.triangles) keep(s, t);
    ++result.decompositions;
    result.decomposition_parts += r.obstacles;
    result.pieces.push_back(r);
    return true;
  }

  void piece(const TriangleSoup& s, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int index) {
    PieceReport r;
    r.index = index;
    r.triangles = s.triangles.size();
    const auto edges = edgeMap(s);
    r.closed = isClosed(edges);
    const double diag = (hi - lo).norm();
    auto skip = [&](const std::string& why) {
      r.kind = PieceKind::Skipped;
      r.note = why;
      ++result.skipped;
      result.skipped_triangles += r.triangles;
      result.pieces.push_back(r);
    };
    if (diag < opt.min_piece_size) {
      skip("smaller than the minimum size (" + fmt(diag) + " m < " + fmt(opt.min_piece_size) + " m)");
      return;
    }
    if (opt.drop_floor_ceiling && (hi.z() - lo.z()) <= std::max(0.3, 2.0 * opt.slab_thickness) &&
        spansMap(lo, hi, map)) {
      skip("floor or ceiling (horizontal, spans the map)");
      return;
    }

    auto hull = importers_detail::convexHull(s.vertices, flatTol(s.vertices));
    if (hull && nearlyConvex(*hull, s, opt.convex_tolerance, budget)) {
      r.kind = PieceKind::Hull;
      r.obstacles = 1;
      for (const auto& t : s.triangles) keep(s, t);
      add("piece_" + std::to_string(index), std::move(*hull));
      ++result.hulls;
      result.pieces.push_back(r);
      return;
    }

    if (hull && r.closed) {
      std::string why;
      if (decompose(s, index, r, why)) return;
      r.note = "closed but not convex; Nef decomposition skipped (" + why + "), used slabs";
      result.warnings.push_back("piece_" + std::to_string(index) + ": " + r.note);
    } else if (!r.closed) {
      r.note = "open surface";
    } else {
      r.note = "flat";
    }
    r.kind = PieceKind::Slabs;
    r.obstacles = slabs(s, index, r);
    result.slabs += r.obstacles;
    ++result.slab_pieces;
    if (r.obstacles == 0) {
      r.kind = PieceKind::Skipped;
      r.note = "all its patches were floors/ceilings";
      --result.slab_pieces;
      ++result.skipped;
    }
    result.pieces.push_back(r);
  }
};

// Worst distance of `points` to the union of `hulls` and `solids` (0 when covered).
double worstDistance(const std::vector<Eigen::Vector3d>& points, const std::vector<Polytope>& hulls,
                     Eigen::Vector3d* worst_point, const std::vector<ObstacleGeometry>& solids = {},
                     CpuBudget* budget = nullptr) {
  double worst = 0.0;
  for (const auto& p : points) {
    charge(budget, hulls.size() + solids.size() + 1, "checking that the obstacles cover the mesh");
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : solids) best = std::min(best, std::max(0.0, s.signedDistance(p).distance));
    // Cheap pass: a hull whose box holds the point and whose planes all have it inside.
    for (const auto& h : hulls) {
      if (best == 0.0) break;
      if ((p.array() < h.min.array() - 1e-9).any() || (p.array() > h.max.array() + 1e-9).any()) continue;
      if (h.planeDistance(p) <= 1e-9) best = 0.0;
    }
    if (best > 0.0) {
      for (const auto& h : hulls) {
        // The box distance is a lower bound of the hull distance: skip hulls that cannot win.
        const Eigen::Vector3d d = (h.min - p).cwiseMax(p - h.max).cwiseMax(Eigen::Vector3d::Zero());
        if (d.norm() >= best) continue;
        if (h.planeDistance(p) >= best) continue;
        best = std::min(best, h.distance(p));
      }
    }
    if (best > worst) {
      worst = best;
      if (worst_point) *worst_point = p;
    }
  }
  return worst;
}

ImportResult runPipeline(const TriangleSoup& raw, const ImportOptions& opt, const std::string& name,
                         ImportResult result, CpuBudget& budget) {
  const auto t0 = Clock::now();
  const InputLocation where{name, "", 0, 0};
  if (raw.triangles.empty()) throw InputError(where, "mesh contains no triangles");
  for (const auto& t : raw.triangles)
    for (int k : t)
      if (k < 0 || k >= int(raw.vertices.size())) throw InputError(where, "triangle index out of range");

  Aabb box;
  for (const auto& t : raw.triangles)
    for (int k : t) box.extend(raw.vertices[k]);
  const double extent = (box.max - box.min).maxCoeff();
  if (!std::isfinite(extent) || extent > kMaxExtent)
    throw InputError(where, "mesh is " + fmt(extent, 6) + " m across after units and scale (limit " +
                                fmt(kMaxExtent, 6) + " m): wrong unit or --scale?");

  const TriangleSoup mesh = weld(raw, std::max(1e-9, 1e-7 * extent), result.degenerate_triangles, budget);
  if (mesh.triangles.empty())
    throw InputError(where, "all " + std::to_string(raw.triangles.size()) +
                                " triangles are degenerate (zero area): nothing to import");
  result.input_triangles = mesh.triangles.size();
  if (result.degenerate_triangles > 0)
    result.warnings.push_back("dropped " + std::to_string(result.degenerate_triangles) + " of " +
                              std::to_string(raw.triangles.size()) + " triangles: zero area");
  for (const auto& t : mesh.triangles)
    for (int k : t) result.mesh_bounds.extend(mesh.vertices[k]);

  Builder b{opt, {result.mesh_bounds.min, result.mesh_bounds.max}, result, {}, {}, 0.0, budget};
  const auto pieces = connectedPieces(mesh);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    b.piece(pieces[i].soup, pieces[i].min, pieces[i].max, int(i));
    if (opt.on_progress) opt.on_progress({"pieces", i + 1, pieces.size(), result.obstacles.size()});
  }

  if (result.obstacles.empty())
    throw InputError(where, "no obstacles left after import: " + std::to_string(result.skipped) +
                                " pieces skipped (see --min-size / --drop-floor)");
  for (const auto& h : b.hulls)
    for (const auto& v : h.vertices) result.map_bounds.extend(v);

  // Coverage (docs/import.md): a map that lets a robot fly through a wall is a bug.
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(7 * b.kept.size());
  for (const auto& t : b.kept) {
    for (int k = 0; k < 3; ++k) {
      samples.push_back(t[k]);
      samples.push_back(0.5 * (t[k] + t[(k + 1) % 3]));
    }
    samples.push_back((t[0] + t[1] + t[2]) / 3.0);
  }
  result.coverage_samples = samples.size();
  result.worst_uncovered_distance = worstDistance(samples, b.hulls, &result.worst_uncovered_point, {}, &budget);
  result.coverage_ok = result.worst_uncovered_distance <= opt.convex_tolerance;
  if (!result.coverage_ok) {
    const auto& p = result.worst_uncovered_point;
    const std::string msg = "coverage check failed: a point of the mesh at (" + fmt(p.x()) + ", " +
                            fmt(p.y()) + ", " + fmt(p.z()) + ") is " + fmt(result.worst_uncovered_distance) +
                            " m outside every obstacle (tolerance " + fmt(opt.convex_tolerance) + " m)";
    if (opt.fail_on_uncovered) throw InputError(where, msg);
    result.warnings.push_back(msg);
  }
  result.seconds += secondsSince(t0);
  return result;
}

// Whether extents (x, y, z) look like a building standing on its side: taller than 10 m and more
// than three times taller than its narrow side.
bool onItsSide(const Eigen::Vector3d& e) { return e.z() > 10.0 && e.z() > 3.0 * std::min(e.x(), e.y()); }

// The warning for a mesh that still stands on its side after import (an explicit --up, or both
// readings implausible). Empty when the shape is plausible.
std::string upAxisDoubt(const ImportResult& r) {
  const Eigen::Vector3d e = r.mesh_bounds.max - r.mesh_bounds.min;
  if (r.mesh_bounds.empty() || !onItsSide(e)) return "";
  const char* other = r.up_axis_used == 'y' ? "--up z" : "--up y";
  return "the mesh is " + fmt(e.z()) + " m tall on a footprint of " + fmt(e.x()) + " x " + fmt(e.y()) +
         " m: if it is a building, it was probably read with the wrong up axis (read as " +
         std::string(1, r.up_axis_used) + " up; try " + other + ")";
}

// `--up auto` decides from the geometry after node transforms, not from the header alone: a file
// whose header says Y up over node transforms that already make it Z up (or the reverse) stands on
// its side when read as the header says. When it does and the other axis makes it plausible, the
// other axis is used, with a warning naming the flag that keeps the header's.
void settleAutoUpAxis(importers_detail::LoadedMesh& m, const ImportOptions& options, ImportResult& result) {
  if (options.up_axis != 'a' || m.soup.vertices.empty()) return;
  Aabb b;
  for (const auto& v : m.soup.vertices) b.extend(v);
  const Eigen::Vector3d e = b.max - b.min;
  const Eigen::Vector3d other(e.x(), e.z(), e.y());  // y and z swap between the two readings
  if (!onItsSide(e) || onItsSide(other)) return;
  // Y up became Z up by (x, y, z) -> (x, -z, y); its inverse reads the file as Z up, and the
  // transform itself reads a file taken as Z up as Y up.
  const bool was_y = m.up_axis == 'y';
  for (auto& v : m.soup.vertices)
    v = was_y ? Eigen::Vector3d(v.x(), v.z(), -v.y()) : Eigen::Vector3d(v.x(), -v.z(), v.y());
  const char header = m.up_axis;
  m.up_axis = was_y ? 'z' : 'y';
  const std::string h(1, header), used(1, m.up_axis);
  result.warnings.push_back("read as " + h + " up (the file's or its format's up axis) the mesh stands on its side (" + fmt(e.z()) +
                            " m tall on a footprint of " + fmt(e.x()) + " x " + fmt(e.y()) + " m); it was read as " +
                            used + " up instead (" + fmt(other.z()) + " m tall); give --up " + h +
                            " to keep the file's axis");
}

}  // namespace

ImportResult importTriangles(const std::vector<Eigen::Vector3d>& vertices,
                             const std::vector<std::array<int, 3>>& triangles, const ImportOptions& options,
                             const std::string& name) {
  if (const std::string bad = options.validate(); !bad.empty()) throw InputError({name, "", 0, 0}, bad);
  ImportResult result;
  result.source_file = name;
  CpuBudget budget(options.time_limit, name);
  return runPipeline({vertices, triangles}, options, name, std::move(result), budget);
}

ImportResult importMesh(const std::string& path, const ImportOptions& options) {
  if (const std::string bad = options.validate(); !bad.empty()) throw InputError({path, "", 0, 0}, bad);
  const auto t0 = Clock::now();
  CpuBudget budget(options.time_limit, path);  // from the start: reading the file counts too
  auto loaded = importers_detail::loadMeshFile(path, options);
  ImportResult result;
  settleAutoUpAxis(loaded, options, result);
  result.source_file = path;
  result.source_format = loaded.format;
  result.source_sha256 = loaded.sha256;
  result.unit_scale = loaded.unit_scale;
  result.up_axis_used = loaded.up_axis;
  if (loaded.non_triangle_primitives > 0)
    result.warnings.push_back("ignored " + std::to_string(loaded.non_triangle_primitives) +
                              " point/line primitives");
  result.seconds = secondsSince(t0);
  result = runPipeline(loaded.soup, options, path, std::move(result), budget);
  if (const std::string doubt = upAxisDoubt(result); !doubt.empty()) result.warnings.push_back(doubt);
  return result;
}

double worstUncoveredDistance(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<Obstacle>& obstacles, Eigen::Vector3d* worst_point) {
  // Convex obstacles as the pipeline's hulls (with their cheap box and plane passes); the other
  // shapes by their exact distance (an inscribed polytope of a sphere would under-report).
  std::vector<Polytope> hulls;
  std::vector<ObstacleGeometry> solids;
  for (const auto& o : obstacles) {
    if (o.shape != ObstacleShape::Convex) {
      solids.emplace_back(o);
    } else if (auto h = importers_detail::convexHull(o.points, 1e-12)) {
      hulls.push_back(std::move(*h));
    }
  }
  return worstDistance(points, hulls, worst_point, solids);
}

std::string mapYaml(const ImportResult& r, const ImportOptions& o, const std::string& map_name) {
  std::ostringstream y;
  y << std::fixed << std::setprecision(6);
  const auto quote = detail::yamlQuoted;
  const std::string file = std::filesystem::path(r.source_file).filename().string();
  y << "# Written by `vleader import`; re-run the import rather than editing by hand.\n";
  y << "# pieces: " << r.pieces.size() << " -> hulls " << r.hulls << ", decompositions " << r.decompositions
    << " (" << r.decomposition_parts << " parts), slab pieces " << r.slab_pieces << " (" << r.slabs
    << " slabs), skipped " << r.skipped << "\n";
  y << "# coverage: worst uncovered distance " << r.worst_uncovered_distance << " m over "
    << r.coverage_samples << " samples\n";
  y << "name: " << quote(map_name) << "\n";
  y << "description: "
    << quote("Imported from " + file + ": " + std::to_string(r.obstacles.size()) + " convex obstacles")
    << "\n";
  y << "source:\n";
  y << "  file: " << quote(file) << "\n";
  y << "  sha256: " << r.source_sha256 << "\n";
  y << "  format: " << quote(r.source_format) << "\n";
  y << "  unit_scale: " << r.unit_scale << "\n";
  y << "  up_axis: " << r.up_axis_used << "\n";
  y << "options:\n";
  y << "  up: " << (o.up_axis == 'a' ? std::string("auto") : std::string(1, o.up_axis)) << "\n";
  y << "  scale: " << o.scale << "\n";
  y << "  tolerance: " << o.convex_tolerance << "\n";
  y << "  slab_thickness: " << o.slab_thickness << "\n";
  y << "  min_size: " << o.min_piece_size << "\n";
  y << "  drop_floor: " << (o.drop_floor_ceiling ? "true" : "false") << "\n";
  y << "  nef_max_faces: " << o.nef_max_faces << "\n";
  y << "  nef_time_limit: " << o.nef_time_limit << "\n";
  y << "obstacles:\n";
  for (const auto& ob : r.obstacles) detail::writeObstacleYaml(y, ob);
  return y.str();
}

}  // namespace vleader
