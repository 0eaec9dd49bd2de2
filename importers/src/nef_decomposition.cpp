// The only translation unit with Nef-polyhedron code: it takes ~1 min and ~2 GB to compile
// (docs/dependencies.md), so nothing else may include these headers.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_decomposition_3.h>

#include <exception>

#include "triangle_soup.hpp"

namespace vleader::importers_detail {

namespace {
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using Nef = CGAL::Nef_polyhedron_3<Kernel>;
namespace PMP = CGAL::Polygon_mesh_processing;
}  // namespace

NefDecomposition decomposeClosedPiece(const TriangleSoup& piece) {
  NefDecomposition out;
  try {
    std::vector<Kernel::Point_3> points;
    points.reserve(piece.vertices.size());
    for (const auto& v : piece.vertices) points.emplace_back(v.x(), v.y(), v.z());
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(piece.triangles.size());
    for (const auto& t : piece.triangles)
      polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});

    // CAD exports mix face orientations; a Nef polyhedron needs a consistently oriented,
    // manifold, closed surface.
    if (!PMP::orient_polygon_soup(points, polygons)) {
      out.error = "surface is not manifold";
      return out;
    }
    Polyhedron mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    if (!CGAL::is_closed(mesh)) {
      out.error = "surface is not closed after orienting";
      return out;
    }
    if (PMP::does_self_intersect(mesh)) {
      out.error = "surface intersects itself";
      return out;
    }
    PMP::orient_to_bound_a_volume(mesh);

    Nef nef(mesh);
    if (nef.is_empty()) {
      out.error = "Nef polyhedron is empty";
      return out;
    }
    CGAL::convex_decomposition_3(nef);

    // Volume 0 is the unbounded outside; every marked volume after it is one convex part.
    auto ci = nef.volumes_begin();
    for (++ci; ci != nef.volumes_end(); ++ci) {
      if (!ci->mark()) continue;
      Polyhedron part;
      nef.convert_inner_shell_to_polyhedron(ci->shells_begin(), part);
      std::vector<Eigen::Vector3d> verts;
      verts.reserve(part.size_of_vertices());
      for (auto v = part.vertices_begin(); v != part.vertices_end(); ++v) {
        const auto& p = v->point();
        verts.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      }
      if (verts.size() >= 4) out.parts.push_back(std::move(verts));
    }
    if (out.parts.empty()) {
      out.error = "decomposition produced no parts";
      return out;
    }
    out.ok = true;
  } catch (const std::exception& e) {
    out.parts.clear();
    out.error = std::string("CGAL: ") + e.what();
  } catch (...) {
    out.parts.clear();
    out.error = "CGAL failed";
  }
  return out;
}

}  // namespace vleader::importers_detail
