#pragma once
// A plain RGB8 image, the unit that flows from the renderer to the PNG writers.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace testbed::sim {

/// An 8-bit RGB image stored row-major with rows top-down (row 0 is the top of
/// the picture, as in PNG), 3 bytes per pixel, no padding between rows.
struct Image {
  int width = 0;                  ///< pixels
  int height = 0;                 ///< pixels
  std::vector<std::uint8_t> rgb;  ///< size 3 * width * height once filled

  /// Byte offset of pixel (x, y) in `rgb`; x counts from the left, y from the top.
  std::size_t Offset(int x, int y) const {
    return 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x));
  }

  /// Exact equality of size and every byte (what "deterministic" means here).
  bool operator==(const Image&) const = default;
};

}  // namespace testbed::sim
