#pragma once
// Reproducible PNG files for rendered frames (libpng).

#include <string>

#include "sim/render/image.h"

namespace testbed::sim {

/// Default zlib level of WritePng. Rendered frames have large flat regions, so
/// the fastest compressing level already gets 640x480 frames to ~20-30 kB (vs
/// 900 kB stored), and encoding speed is what keeps the frame writer from
/// slowing the renderer. Fixed so output bytes are reproducible.
inline constexpr int kPngCompressionLevel = 1;

/// Writes `image` as an 8-bit RGB, non-interlaced PNG. The bytes depend only on
/// the pixels (fixed compression settings, no tIME or other metadata chunks).
/// The file is written to `path + ".tmp"` and renamed to `path` when complete,
/// so readers never see a half-written file (on failure the .tmp is removed).
/// Throws std::invalid_argument if the image is empty or its buffer does not
/// hold 3 * width * height bytes, and std::runtime_error naming the path and
/// the system error (errno text) or libpng's message on any I/O failure.
void WritePng(const std::string& path, const Image& image);

/// WritePng with an explicit zlib level in [0, 9] (0: stored, fastest and
/// largest; 9: smallest and slowest); the bytes stay a pure function of the
/// pixels and the level. Throws std::invalid_argument for a level out of range.
void WritePng(const std::string& path, const Image& image, int compression_level);

/// Reads a PNG of any bit depth and colour type into 8-bit RGB (palette and
/// grey are expanded, 16-bit is reduced, alpha is dropped).
/// Throws std::runtime_error naming the path on any failure.
Image ReadPng(const std::string& path);

}  // namespace testbed::sim
