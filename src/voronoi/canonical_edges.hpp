// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the finite edges of a CGAL triangulation, each once, named by a face chosen from the
// vertices' info. CGAL's finite_edges() names an edge by whichever of its two faces lies at the
// lower address, so the face a certificate evaluates (and with it an interval's width: a power
// test on f's three vertices and g's opposite one, or on g's and f's) would depend on the heap,
// and a build could certify in one process and fall back in the next.
// In: a triangulation whose finite vertices carry distinct int info (candidate or location
// numbers). Out: visit(edge) for every finite edge, in the faces' container order (which
// depends only on the operations that built the triangulation), as the (face, i) in which the
// edge runs from the smaller info to the larger counter-clockwise. The face may be infinite.
namespace hovcov::detail {

template <class Tr, class Visit>
void for_each_finite_edge(const Tr& tr, Visit&& visit) {
  if (tr.dimension() < 2) {
    for (const auto& e : tr.finite_edges()) visit(e);  // one face per edge: nothing to choose
    return;
  }
  for (const auto f : tr.all_face_handles()) {
    for (int i = 0; i < 3; ++i) {
      const auto a = f->vertex(Tr::ccw(i)), b = f->vertex(Tr::cw(i));
      if (!tr.is_infinite(a) && !tr.is_infinite(b) && a->info() < b->info()) visit(typename Tr::Edge(f, i));
    }
  }
}

}  // namespace hovcov::detail
