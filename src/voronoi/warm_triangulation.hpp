// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal: the warm start's triangulation. A level whose candidates are an earlier build's
// takes that build's faces (LevelStructure::faces) as its triangulation, with no insertion;
// the certificates of the level then decide whether it is this input's. In: points and faces.
// Out: the CGAL triangulation data structure made from them, or false when the faces are no
// closed-up triangulated disk; and the test that a hull turns around once.
#include <cstddef>
#include <numeric>
#include <vector>

namespace hovcov::detail {

// Warm start: makes the empty triangulation `tr` the one with the given finite faces
// (LevelStructure::faces over `points`), its hull closed by infinite faces, vertex infos the
// point indices. False when the faces are not a closed-up triangulated disk that uses every
// point once (then `tr` is to be discarded). Only the combinatorics is built here; that it is
// the right triangulation is for the caller's certificates.
template <class Tr, class Point>
bool triangulation_from_faces(Tr& tr, const std::vector<Point>& points, const std::vector<int>& faces,
                              std::vector<typename Tr::Vertex_handle>& vertex_of) {
  using VH = typename Tr::Vertex_handle;
  using FH = typename Tr::Face_handle;
  const int m = static_cast<int>(points.size());
  const int nf = static_cast<int>(faces.size() / 3);
  if (m < 3 || nf == 0 || faces.size() % 3 != 0) return false;
  for (int v : faces)
    if (v < 0 || v >= m) return false;
  // The finite faces' directed edges (face f's edge i runs from corner i+1 to corner i+2),
  // bucketed by their first vertex: a twin is found among its second vertex's few edges.
  constexpr int next[5] = {0, 1, 2, 0, 1};
  auto corner = [&](int f, int i) { return faces[3 * f + next[i]]; };
  struct Out {
    int to, face_edge;  // 3 f + i
  };
  std::vector<int> start(m + 1, 0);
  std::vector<Out> edge(3 * static_cast<std::size_t>(nf));
  for (int v : faces) ++start[v + 1];  // every corner starts one edge of its face
  std::partial_sum(start.begin(), start.end(), start.begin());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int i = 0; i < 3; ++i) edge[fill[corner(f, i + 1)]++] = {corner(f, i + 2), 3 * f + i};
  }
  auto twin = [&](int f, int i) {  // the finite face-edge from corner i+2 to corner i+1, or -1
    const int a = corner(f, i + 2), b = corner(f, i + 1);
    int found = -1;
    for (int e = start[a]; e < start[a + 1]; ++e)
      if (edge[e].to == b) {
        if (found >= 0) return -2;  // an edge twice the same way: no surface
        found = edge[e].face_edge;
      }
    return found;
  };
  // Hull edges (no twin) a -> b, each closed by the infinite face (inf, b, a); its other two
  // neighbours are the infinite faces of the hull edges ending at a and starting at b.
  std::vector<int> twin_of(3 * static_cast<std::size_t>(nf));
  std::vector<int> hull_from(m, -1), hull_to(m, -1);  // infinite face of the hull edge from / to v
  int hull = 0;
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int t = twin(f, i);
      if (t == -2) return false;
      twin_of[3 * f + i] = t;
      if (t >= 0) continue;
      const int a = corner(f, i + 1), b = corner(f, i + 2);
      if (hull_from[a] >= 0 || hull_to[b] >= 0) return false;  // the hull is no simple cycle
      hull_from[a] = hull_to[b] = hull++;
      twin_of[3 * f + i] = -1 - (hull - 1);
    }
  // A sphere (the disk closed by the infinite vertex): V - E + F = 2 with E = 3F/2.
  if (2 * (m + 1) != nf + hull + 4) return false;
  auto& tds = tr.tds();
  const VH inf = tr.infinite_vertex();
  // An empty triangulation (dimension -1) keeps its infinite vertex in a one-vertex face of its
  // own; left in place, it would be a face of the result with null corners.
  if (tr.dimension() == -1 && inf->face() != FH()) tds.delete_face(inf->face());
  vertex_of.assign(m, VH());
  for (int c = 0; c < m; ++c) {
    vertex_of[c] = tds.create_vertex();
    vertex_of[c]->set_point(points[c]);
    vertex_of[c]->info() = c;
  }
  tds.set_dimension(2);
  std::vector<FH> finite(nf), infinite(hull);
  for (int f = 0; f < nf; ++f)
    finite[f] = tds.create_face(vertex_of[corner(f, 0)], vertex_of[corner(f, 1)], vertex_of[corner(f, 2)]);
  std::vector<int> hull_a(hull);  // the hull edge's first vertex
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const int t = twin_of[3 * f + i];
      if (t >= 0) {
        finite[f]->set_neighbor(i, finite[t / 3]);
        continue;
      }
      const int h = -1 - t, a = corner(f, i + 1), b = corner(f, i + 2);
      hull_a[h] = a;
      infinite[h] = tds.create_face(inf, vertex_of[b], vertex_of[a]);
      infinite[h]->set_neighbor(0, finite[f]);
      finite[f]->set_neighbor(i, infinite[h]);
    }
  for (int h = 0; h < hull; ++h) {
    const int a = hull_a[h], b = infinite[h]->vertex(1)->info();
    if (hull_to[a] < 0 || hull_from[b] < 0) return false;
    infinite[h]->set_neighbor(1, infinite[hull_to[a]]);
    infinite[h]->set_neighbor(2, infinite[hull_from[b]]);
  }
  for (int f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) finite[f]->vertex(i)->set_face(finite[f]);
  if (hull == 0) return false;
  inf->set_face(infinite[0]);
  for (int c = 0; c < m; ++c)
    if (vertex_of[c]->face() == FH()) return false;
  return true;
}

// True when the closed polygon whose edge vectors are given (dx[i], dy[i] as certain-sign
// tests) turns around once: its edge directions pass from the lower to the upper half-plane
// exactly once. A polygon whose every turn has one sign is convex iff so (a pentagram is not).
// `upper(i)`: 1 upper, 0 lower, -1 uncertain.
template <class Upper>
bool winds_once(std::size_t h, const Upper& upper) {
  int changes = 0, first = upper(0), previous = first;
  if (first < 0) return false;
  for (std::size_t i = 1; i <= h; ++i) {
    const int u = i == h ? first : upper(i);
    if (u < 0) return false;
    changes += u != previous;
    previous = u;
  }
  return changes == 2;
}

}  // namespace hovcov::detail
