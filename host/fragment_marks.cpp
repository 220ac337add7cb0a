// Per-component mass, momentum and centre of mass over fragment_labels, classified by the rules
// of analyse_fragments (host/fragments.cpp), for the pictures' marks.
#include "fragment_marks.hpp"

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
  FragmentMarks fm;
  fm.label = fragment_labels(m, st.broken);
  int nc = 0;
  for (int l : fm.label) nc = std::max(nc, l + 1);

  // A component holds an intact cell when one of its cells has no ruptured bond (all the
  // cell's nodes are then in it).
  std::vector<char> intact(nc, 0);
  std::size_t cell = 0;
  for (const CellBlockHost* b : m.blocks()) {
    const std::uint32_t bonds = (1u << b->bonds_per_cell()) - 1u;
    for (std::size_t c = 0; c < b->ncell; ++c, ++cell)
      if (!(st.broken[cell] & bonds)) intact[fm.label[b->nodes[c * b->N]]] = 1;
  }
  std::vector<EjectedPiece> piece(nc);
  for (std::size_t n = 0; n < nn; ++n) {
    EjectedPiece& p = piece[fm.label[n]];
    const double mn = m.mass[n];
    ++p.nodes;
    p.mass += mn;
    p.x += mn * st.x[n], p.y += mn * st.y[n];
    p.vx += mn * st.vx[n], p.vy += mn * st.vy[n];
  }
  for (int f = 0; f < nc; ++f) {
    EjectedPiece& p = piece[f];
    p.label = f;
    if (p.mass > 0) p.x /= p.mass, p.y /= p.mass, p.vx /= p.mass, p.vy /= p.mass;
    if (fm.main_body < 0 || p.mass > piece[fm.main_body].mass) fm.main_body = f;  // ties: the lowest label
  }
  fm.kind.assign(nc, PieceKind::fragment);
  fm.rank.assign(nc, -1);
  std::vector<int> detached;
  for (int f = 0; f < nc; ++f) {
    EjectedPiece& p = piece[f];
    if (f == fm.main_body) p.kind = PieceKind::main_body;
    else if (p.nodes < o.min_fragment_nodes || !intact[f]) p.kind = PieceKind::debris;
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
