#include "vleader/render/image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace vleader::render {
namespace {

int pixelDelta(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

}  // namespace

CompareResult compareImages(const Image& actual, const Image& expected, const CompareThresholds& thresholds) {
  CompareResult r;
  std::ostringstream msg;
  if (actual.width != expected.width || actual.height != expected.height) {
    r.size_mismatch = true;
    msg << "size " << actual.width << "x" << actual.height << " differs from expected " << expected.width
        << "x" << expected.height;
    r.message = msg.str();
    return r;
  }
  double sum = 0;
  int maxd = 0;
  const std::size_t n = std::size_t(actual.width) * actual.height;
  for (std::size_t i = 0; i < n; ++i) {
    const int d = pixelDelta(&actual.rgba[i * 4], &expected.rgba[i * 4]);
    maxd = std::max(maxd, d);
    sum += d;
    if (d) ++r.differing_pixels;
  }
  r.max_delta = maxd;
  r.mean_delta = n ? sum / double(n) : 0.0;
  r.passed = r.max_delta <= thresholds.max_pixel && r.mean_delta <= thresholds.mean;
  msg << "max delta " << r.max_delta << " (threshold " << thresholds.max_pixel << "), mean delta "
      << r.mean_delta << " (threshold " << thresholds.mean << "), " << r.differing_pixels << " pixels differ";
  r.message = msg.str();
  return r;
}

Image diffImage(const Image& actual, const Image& expected) {
  const int w = std::max(actual.width, expected.width), h = std::max(actual.height, expected.height);
  Image out(w, h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* o = out.pixel(x, y);
      o[3] = 255;
      if (x >= actual.width || y >= actual.height || x >= expected.width || y >= expected.height) {
        o[2] = 255;  // outside one of the images: blue
        continue;
      }
      const int d = pixelDelta(actual.pixel(x, y), expected.pixel(x, y));
      // Small deltas are boosted so a single off-by-a-few pixel is still visible.
      o[0] = std::uint8_t(d == 0 ? 0 : std::min(255, 64 + d * 3));
      o[1] = std::uint8_t(d == 0 ? 0 : std::min(255, d));
    }
  }
  return out;
}

CompareResult compareWithGolden(const Image& actual, const std::string& golden_path,
                                const std::string& failure_dir, const CompareThresholds& thresholds, bool update) {
  namespace fs = std::filesystem;
  if (update) {
    writePng(actual, golden_path);
    CompareResult r;
    r.passed = true;
    r.message = "updated " + golden_path;
    return r;
  }
  CompareResult r;
  const std::string stem = fs::path(golden_path).stem().string();
  const std::string actual_path = (fs::path(failure_dir) / (stem + ".actual.png")).string();
  const std::string diff_path = (fs::path(failure_dir) / (stem + ".diff.png")).string();
  if (!fs::exists(golden_path)) {
    writePng(actual, actual_path);
    r.message = "golden image " + golden_path + " missing; actual written to " + actual_path +
                " (update the golden files to create it)";
    return r;
  }
  // The golden file went through PNG (RGB): compare against the same round trip of `actual`.
  Image expected = readPng(golden_path);
  r = compareImages(actual, expected, thresholds);
  if (!r.passed) {
    writePng(actual, actual_path);
    writePng(diffImage(actual, expected), diff_path);
    r.message = golden_path + ": " + r.message + "; actual: " + actual_path + ", diff: " + diff_path;
  }
  return r;
}

}  // namespace vleader::render
