#pragma once
// The SQP's quasi-Newton matrix carried from one leader MPC step to the next (private to planner/).

#include <Eigen/Core>

namespace vleader {

/// The quasi-Newton matrix of the previous MPC solve mapped onto the shifted vector
/// (shiftExtendedVector): element j + 1 becomes j for the fixed part, the first variable element
/// becomes the new last fixed one, and the rest stay or move up by one when an element was
/// removed. The one new element gets the diagonal of its predecessor. A principal submatrix of a
/// positive definite matrix plus a positive diagonal block stays positive definite.
/// `old` is n × n over the old vector (5 variables per element) with `old_fixed` fixed elements;
/// returns the matrix over `new_elements` elements, or an empty one when the shapes do not match
/// one shift (the caller then starts from the identity).
Eigen::MatrixXd shiftedHessian(const Eigen::MatrixXd& old, int old_fixed, int new_elements, int fixed);

}  // namespace vleader
