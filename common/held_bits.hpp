// A held node's mask, on the host and in the node kernels: which components are held, and
// whether its x hold is a wall on the +x side that can only push (−x): the SFUT's retreating
// support (sfut.release_speed_m_s), which the node leaves for good at the first step the wall
// would have to pull it (kernels/node_update.hpp).
#pragma once
#include <cstdint>

namespace gbdvib::held_bits {
constexpr std::uint8_t x = 1u, y = 2u, x_wall = 4u;
}  // namespace gbdvib::held_bits
