#pragma once
// The defaults of every figure of a flight or plan, in one place: the scenario's `render` block,
// `vleader render`, the import preview and the figure code all start from these
// (docs/scenario-format.md, "render").

namespace vleader {

inline constexpr int kFigureWidth = 1600;          ///< [px]
inline constexpr int kFigureHeight = 1000;         ///< [px]
inline constexpr double kFigureAzimuthDeg = -60;   ///< 3D camera about +Z, from +X (matplotlib's azim)
inline constexpr double kFigureElevationDeg = 35;  ///< 3D camera above the horizon

}  // namespace vleader
