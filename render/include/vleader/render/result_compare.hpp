#pragma once
// The figures of two result directories side by side (`vleader compare`): every figures/*.png
// with the golden-image comparator (image_compare.hpp). The logs are results'
// (results/result_compare.hpp).

#include <string>
#include <vector>

#include "vleader/render/image_compare.hpp"
#include "vleader/results/result_compare.hpp"

namespace vleader::render {

/// Every PNG under figures/ of both directories, by name, in name order. A figure that does not
/// pass gives one difference (the comparator's line) and, with a non-empty `diff_dir`, its diff
/// image as diff_dir/<name>.diff.png. Throws InputError naming a figure found on one side only,
/// or a PNG that cannot be read; no figures/ on either side is nothing to compare.
std::vector<FileDifference> compareResultFigures(const std::string& expected_dir, const std::string& actual_dir,
                                                 const CompareThresholds& thresholds, const std::string& diff_dir);

}  // namespace vleader::render
