// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The back ends that draw a Scene (hovcov/render/scene.hpp): PNG through OSMesa (the pixels of
/// hovcov/render/figures.hpp), PDF through Cairo, SVG written directly; the format follows the
/// file name.
///
/// Vector output: one scene unit is 1/dpi inch (the page is width/dpi by height/dpi inches);
/// text is text (SVG `<text>` elements in the DejaVu Sans family; in PDF, Cairo's embedded
/// subset of the same font file, so the text can be searched and copied). The SVG is written here,
/// not by Cairo, because Cairo's SVG surface writes every glyph as an outline (`<symbol>` +
/// `<use>`), not text, and groups paths as it sees fit; here every Shape is one `<path>`.
/// All three outputs are deterministic: the same scene gives the same bytes (the PDF carries no
/// creation date).
///
/// Thread-safety: any number of calls at once (draw_png serialises its OpenGL part internally).
#include <string>

#include "hovcov/render/image.hpp"
#include "hovcov/render/scene.hpp"

namespace hovcov::render {

/// The file formats of figures.
enum class FigureFormat { png, svg, pdf };

/// @param path  a file name ending in .png, .svg or .pdf (any letter case).
/// @return its format.
/// @throws InvalidInput  naming the file, for any other ending.
FigureFormat figure_format(const std::string& path);
/// @return "png", "svg" or "pdf".
const char* extension_of(FigureFormat format);
/// @param name  "png", "svg" or "pdf" (the YAML `output.formats` entries).
/// @throws InvalidInput  for any other.
FigureFormat parse_figure_format(const std::string& name);

/// Rasterises the scene: shapes, paths, markers and rasters in order on a `supersample`-times
/// larger canvas (OSMesa for the leading paths, the rest painted as exact row spans; see
/// src/render/gl_canvas.hpp), box-filtered down, then the text (FreeType).
/// @param scene        the figure.
/// @param supersample  1..8, lowered so that the canvas side stays within 16384.
/// @return scene.width() x scene.height() pixels.
/// @throws InvalidInput  for a supersample out of range.  @throws std::runtime_error  as OSMesa
///         or FreeType fail (no context, no font).
Image draw_png(const Scene& scene, int supersample = 2);

/// @param scene  the figure.
/// @param dpi    scene units per inch, > 0.
/// @return the bytes of an SVG 1.1 file.
/// @throws InvalidInput  for dpi <= 0.
std::string draw_svg(const Scene& scene, double dpi = 100.0);

/// @param scene  the figure.
/// @param dpi    scene units per inch, > 0.
/// @return the bytes of a one-page PDF file (Cairo).
/// @throws InvalidInput  for dpi <= 0.  @throws std::runtime_error  if Cairo or the font fails.
std::string draw_pdf(const Scene& scene, double dpi = 100.0);

/// Writes the scene to `path` in the format of its name, whole or not at all.
/// @param path         ends in .png, .svg or .pdf; its directory must exist.
/// @param supersample  for PNG.
/// @param dpi          for SVG and PDF (and as the PNG's nothing: PNG carries no dpi).
/// @throws InvalidInput  for another ending, or as the draw_* functions.
/// @throws io::IoError  the file cannot be written; nothing is left behind.
void write_scene(const std::string& path, const Scene& scene, int supersample = 2, double dpi = 100.0);

}  // namespace hovcov::render
