// What a picture marks of the fragments of one state: per node its component and whether that
// is the main body, a fragment or debris (the rules of fragments.hpp), and the pieces moving
// out of the free face faster than the threshold, with their centre of mass and velocity for
// the arrows.
#pragma once
#include <cstdint>
#include <vector>

#include "host/analysis/fragments.hpp"

namespace gbdvib {

enum class PieceKind : std::uint8_t { main_body = 0, fragment = 1, debris = 2 };

// A component moving out of the free face faster than FragmentOptions::speed_threshold.
struct EjectedPiece {
  int label = 0;            // its component (fragment_labels)
  PieceKind kind = PieceKind::fragment;
  int nodes = 0;
  double mass = 0;          // kg per m
  double x = 0, y = 0;      // centre of mass, current positions (m)
  double vx = 0, vy = 0;    // centre-of-mass velocity (m/s)
};

struct FragmentMarks {
  std::vector<int> label;         // per node: its component (fragment_labels)
  std::vector<PieceKind> kind;    // per component
  std::vector<int> rank;          // per component: among the detached fragments by mass, 0 the heaviest; −1 otherwise
  std::vector<EjectedPiece> ejected;  // fragments and debris, the heaviest first
  int main_body = -1;             // the heaviest component
  int fragments_ejected() const;  // the fragments (not debris) among `ejected`
};

// The marks of a state: the main body is the heaviest component, debris a detached component of
// fewer than o.min_fragment_nodes nodes or without an intact cell, ejected what moves out along
// o.normal faster than o.speed_threshold (centre-of-mass speed), as analyse_fragments counts.
// Throws std::invalid_argument when the state does not match the model.
FragmentMarks mark_fragments(const HostModel& m, const StateSnapshot& st, const FragmentOptions& o);

}  // namespace gbdvib
