// The components of find_components (host/analysis/fragments.cpp) with their centres of mass, classified
// by the same rules as the burst figures (is_debris), for the pictures' marks.
#include "host/pictures/fragment_marks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gbdvib {

int FragmentMarks::fragments_ejected() const {
  return int(std::count_if(ejected.begin(), ejected.end(), [](const EjectedPiece& p) { return p.kind == PieceKind::fragment; }));
}

FragmentMarks mark_fragments(const HostModel& m, const StateSnapshot& st, const FragmentOptions& o) {
  const std::size_t nn = m.num_nodes();
  if (st.x.size() != nn || st.y.size() != nn || st.vx.size() != nn || st.vy.size() != nn || m.mass.size() != nn)
    throw std::invalid_argument("fragment marks: the state's positions and velocities do not match the model's " +
                                std::to_string(nn) + " nodes");
  const double len = std::hypot(o.normal_x, o.normal_y);
  if (!(len > 0)) throw std::invalid_argument("fragment marks: the free face's normal is zero");
  // The components, their mass, momentum and intact cells as the burst figures count them.
  const Components k = find_components(m, st);
  FragmentMarks fm;
  fm.label = k.label;
  fm.main_body = k.main_body;
  const int nc = int(k.pieces.size());
  std::vector<EjectedPiece> piece(nc);
  for (std::size_t n = 0; n < nn; ++n) {  // centres of mass (the components keep no positions)
    EjectedPiece& p = piece[fm.label[n]];
    p.x += m.mass[n] * st.x[n], p.y += m.mass[n] * st.y[n];
  }
  for (int f = 0; f < nc; ++f) {
    const Component& c = k.pieces[f];
    EjectedPiece& p = piece[f];
    p.label = f;
    p.nodes = c.nodes;
    p.mass = c.mass;
    if (c.mass > 0) p.x /= c.mass, p.y /= c.mass, p.vx = c.px / c.mass, p.vy = c.py / c.mass;
  }
  fm.kind.assign(nc, PieceKind::fragment);
  fm.rank.assign(nc, -1);
  std::vector<int> detached;
  for (int f = 0; f < nc; ++f) {
    EjectedPiece& p = piece[f];
    if (f == fm.main_body) p.kind = PieceKind::main_body;
    else if (is_debris(k.pieces[f], o)) p.kind = PieceKind::debris;
    else detached.push_back(f);
    fm.kind[f] = p.kind;
    // a massless node (in no cell) moves nothing
    if (p.kind != PieceKind::main_body && p.mass > 0 && (p.vx * o.normal_x + p.vy * o.normal_y) / len > o.speed_threshold)
      fm.ejected.push_back(p);
  }
  std::stable_sort(detached.begin(), detached.end(), [&](int a, int b) { return piece[a].mass > piece[b].mass; });
  for (std::size_t r = 0; r < detached.size(); ++r) fm.rank[detached[r]] = int(r);
  std::stable_sort(fm.ejected.begin(), fm.ejected.end(),
                   [](const EjectedPiece& a, const EjectedPiece& b) { return a.mass > b.mass; });
  return fm;
}

}  // namespace gbdvib
