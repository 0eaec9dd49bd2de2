#pragma once
// The file formats a figure can be written in (docs/outputs.md): PNG (rasterised with OpenGL),
// SVG and PDF (vector: lines as strokes, text as text; 3D views embedded as images).

#include <optional>
#include <string>

namespace vleader::render {

enum class FigureFormat { Png, Svg, Pdf };

/// "png", "svg" or "pdf".
const char* extension(FigureFormat format);

/// The format named "png", "svg" or "pdf" (lower case); nullopt for anything else.
std::optional<FigureFormat> parseFigureFormat(const std::string& name);

/// The format a file name's extension names: ".svg" and ".pdf" (any case), PNG otherwise.
FigureFormat formatOfPath(const std::string& path);

}  // namespace vleader::render
