#pragma once
// Golden-image comparison (after Magnum's CompareImage): a per-pixel delta is the
// largest absolute channel difference (0-255); an image passes when both the largest delta
// and the mean delta over all pixels are within their thresholds.

#include <string>

#include "vleader/render/image.hpp"

namespace vleader::render {

struct CompareThresholds {
  double max_pixel = 0.0;  ///< largest allowed per-pixel delta, 0-255
  double mean = 0.0;       ///< largest allowed mean delta over all pixels
};

struct CompareResult {
  bool passed = false;
  bool size_mismatch = false;
  double max_delta = 0.0;
  double mean_delta = 0.0;
  long differing_pixels = 0;  ///< pixels with a non-zero delta
  std::string message;        ///< one line: what failed and by how much
};

CompareResult compareImages(const Image& actual, const Image& expected, const CompareThresholds& thresholds);

/// The difference image: black where equal, brighter red where the delta is larger.
Image diffImage(const Image& actual, const Image& expected);

/// Compares `actual` with the golden PNG at `golden_path`. With `update`, the golden file is
/// (re)written instead and the result passes with message "updated" (the caller decides: the
/// golden test takes it from its environment, the library reads none). On failure (including a
/// missing golden file) writes `<name>.actual.png` and `<name>.diff.png` into `failure_dir`
/// and names them in the message.
CompareResult compareWithGolden(const Image& actual, const std::string& golden_path,
                                const std::string& failure_dir, const CompareThresholds& thresholds,
                                bool update = false);

}  // namespace vleader::render
