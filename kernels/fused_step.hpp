// The step between samples on a host backend as one pass over tiles (the plan and why it gives
// the unfused step's bits: kernels/step_tiles.hpp). A work item is a part; in it, tile after
// tile, each block's cells of the tile through the block's force kernel (packed where the
// unfused pass packs them), then the free nodes that no later cell reads. Then the late nodes,
// and the held nodes (kernels/node_update.hpp) as in the unfused step. The parts go to the
// threads dynamically: which thread takes a part changes no operation, only when it is done.
//
// Host only: the part loop is plain C++ over std::vector plans and the cell ranges are called
// through std::function, once per block per tile (a few thousand cells each). A device keeps
// the two kernels (one cell, one node per thread; coalesced).
#pragma once
#include <array>
#include <functional>

#include "device_state.hpp"
#include "step_tiles.hpp"

namespace gbdvib {

struct FusedStep {
  StepTiles plan;
  // The engine's node state with free_nodes = the plan's tile_nodes / late_nodes: what the
  // FreeNodeUpdates of the two node lists run on (made once with the plan).
  NodeState inline_ns, late_ns;
  std::array<std::function<void(int, int)>, 4> cells;  // block k's cells [b, e) through its force kernel

  // FreeNode: a FreeNodeUpdate on inline_ns (inline) and on late_ns (late).
  template <class FreeNode>
  void run(const FreeNode& inline_nodes, const FreeNode& late) const {
    const StepTiles& p = plan;
    const auto& blocks = cells;
    Kokkos::parallel_for(
        "fused_step", Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Dynamic>>(0, p.npart), [&](const int q) {
          for (int t = p.part_begin[std::size_t(q)]; t < p.part_begin[std::size_t(q) + 1]; ++t) {
            for (std::size_t k = 0; k < 4; ++k) {
              const int b = p.cell_begin[k][std::size_t(t)], e = p.cell_begin[k][std::size_t(t) + 1];
              if (b < e) blocks[k](b, e);
            }
            for (int i = p.tile_node_ptr[std::size_t(t)]; i < p.tile_node_ptr[std::size_t(t) + 1]; ++i) inline_nodes(i);
          }
        });
    if (!p.late_nodes.empty())
      Kokkos::parallel_for("late_node_update", Kokkos::RangePolicy<ExecSpace>(0, int(p.late_nodes.size())), late);
  }
};

}  // namespace gbdvib
