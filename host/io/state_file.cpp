#include "host/io/state_file.hpp"

#include "host/case/atomic_file.hpp"
#include "host/io/h5_writer.hpp"

#include <cstdio>
#include <stdexcept>

namespace gbdvib {
void write_state(const std::string& path, const HostModel& model, const StateSnapshot& s) {
  AtomicFile file(path, "the state file");  // nothing half-written stays behind
  {
    H5Writer w(file.tmp());
    w.dataset("step", std::vector<double>{double(s.step)}, 0, "1");
    w.dataset("time", std::vector<double>{s.time}, 0, "s");
    w.dataset("x0", model.x, 0, "m");
    w.dataset("y0", model.y, 0, "m");
    w.dataset("x", s.x, 0, "m");
    w.dataset("y", s.y, 0, "m");
    w.dataset("vx", s.vx, 0, "m/s");
    w.dataset("vy", s.vy, 0, "m/s");
    std::vector<int> nodes, shape;
    for (const CellBlockHost* b : model.blocks())
      for (std::size_t c = 0; c < b->ncell; ++c) {
        shape.push_back(b->N);
        for (int a = 0; a < 4; ++a) nodes.push_back(a < b->N ? b->nodes[c * b->N + a] : -1);
      }
    w.dataset("cell_nodes", nodes, 4, "node ids, 4 per cell (-1 pads a triangle)");
    w.dataset("cell_shape", shape, 0, "nodes per cell");
    w.dataset("broken", s.broken, 0,
              "bit mask per cell: bonds, then angles, then shear-failed interface bonds from bit 26");
    w.dataset("shear_force", s.shear_force, 0, "N/m");
  }
  file.commit();
}

StateSnapshot read_state(const std::string& path) {
  const H5Reader f(path, "state file");
  StateSnapshot s;
  s.step = (long long)f.dataset<double>("step").at(0);
  s.time = f.dataset<double>("time").at(0);
  s.x = f.dataset<double>("x");
  s.y = f.dataset<double>("y");
  s.vx = f.dataset<double>("vx");
  s.vy = f.dataset<double>("vy");
  s.broken = f.dataset<std::uint32_t>("broken");
  s.shear_force = f.dataset<double>("shear_force");
  return s;
}

}  // namespace gbdvib
