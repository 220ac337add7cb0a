#include "host/io/state_file.hpp"

#include "host/case/atomic_file.hpp"
#include "host/io/h5_writer.hpp"

#include <cstdio>
#include <stdexcept>

namespace gbdvib {

void write_state_datasets(H5Writer& w, const StateSnapshot& s, const HostModel* reference) {
  if (reference) {
    w.dataset("step", std::vector<double>{double(s.step)}, 0, "1");
    w.dataset("time", std::vector<double>{s.time}, 0, "s");
    w.dataset("x0", reference->x, 0, "m");
    w.dataset("y0", reference->y, 0, "m");
  }
  w.dataset("x", s.x, 0, "m");
  w.dataset("y", s.y, 0, "m");
  w.dataset("vx", s.vx, 0, "m/s");
  w.dataset("vy", s.vy, 0, "m/s");
  if (reference) {
    std::vector<int> nodes, shape;
    for (const CellBlockHost* b : reference->blocks())
      for (std::size_t c = 0; c < b->ncell; ++c) {
        shape.push_back(b->N);
        for (int a = 0; a < 4; ++a) nodes.push_back(a < b->N ? b->nodes[c * b->N + a] : -1);
      }
    w.dataset("cell_nodes", nodes, 4, "node ids, 4 per cell (-1 pads a triangle)");
    w.dataset("cell_shape", shape, 0, "nodes per cell");
  }
  // Each file keeps the description it has always had: the final state, read without the code,
  // names the bits.
  w.dataset("broken", s.rupture_mask, 0,
            reference ? "bit mask per cell: bonds, then angles, then shear-failed interface bonds from bit 26"
                      : "rupture mask per cell");
  w.dataset("shear_force", s.shear_force, 0, "N/m");
}

void read_state_datasets(const H5Reader& r, StateSnapshot& s, const char* kind) {
  s.x = r.required<double>("x", kind);
  s.y = r.required<double>("y", kind);
  s.vx = r.required<double>("vx", kind);
  s.vy = r.required<double>("vy", kind);
  s.rupture_mask = r.required<std::uint32_t>("broken", kind);
  s.shear_force = r.required<double>("shear_force", kind);
}

void write_state(const std::string& path, const HostModel& model, const StateSnapshot& s) {
  AtomicFile file(path, "the state file");  // nothing half-written stays behind
  {
    H5Writer w(file.tmp());
    write_state_datasets(w, s, &model);
  }
  file.commit();
}

StateSnapshot read_state(const std::string& path) {
  const H5Reader f(path, "state file");
  StateSnapshot s;
  s.step = (long long)f.required<double>("step", "gbdvib state file").at(0);
  s.time = f.required<double>("time", "gbdvib state file").at(0);
  read_state_datasets(f, s, "gbdvib state file");
  return s;
}

}  // namespace gbdvib
