#pragma once
// The one 6-connected flood fill (4-connected on a grid one voxel thick) over a grid stored
// x fastest. From `seed`, every voxel reachable through voxels that `inside(index)` accepts is
// marked in `visited` (one byte per voxel; nonzero: taken already, never entered again) and
// passed once to `visit(index, i, j, k)`. A shared `visited` lets one grid be labelled by many
// fills, or filled from many seeds.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cardio {

template <class Inside, class Visit>
void floodFill6(const std::array<int, 3>& dims, std::size_t seed,
                std::vector<std::uint8_t>& visited, Inside&& inside, Visit&& visit) {
  if (visited[seed] || !inside(seed)) return;
  const std::size_t nx = dims[0], nxy = nx * dims[1];
  std::vector<std::size_t> stack{seed};
  visited[seed] = 1;
  auto enter = [&](bool onGrid, std::size_t q) {
    if (onGrid && !visited[q] && inside(q)) {
      visited[q] = 1;
      stack.push_back(q);
    }
  };
  while (!stack.empty()) {
    const std::size_t n = stack.back();
    stack.pop_back();
    const int i = static_cast<int>(n % nx), j = static_cast<int>((n / nx) % dims[1]),
              k = static_cast<int>(n / nxy);
    visit(n, i, j, k);
    enter(i + 1 < dims[0], n + 1);
    enter(i > 0, n - 1);
    enter(j + 1 < dims[1], n + nx);
    enter(j > 0, n - nx);
    enter(k + 1 < dims[2], n + nxy);
    enter(k > 0, n - nxy);
  }
}

}  // namespace cardio
