// SPDX-License-Identifier: GPL-3.0-or-later
// The scene's checks, the format by file name, and writing a scene in it.
#include "hovcov/render/scene.hpp"

#include <algorithm>
#include <cctype>

#include "hovcov/error.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/render/backends.hpp"
#include "hovcov/render/render_config.hpp"

namespace hovcov::render {

Scene::Scene(int width, int height, Rgb background) : width_(width), height_(height), background_(background) {
  if (width < 1 || height < 1 || width > config::max_image_side || height > config::max_image_side) {
    throw InvalidInput("figure size " + std::to_string(width) + "x" + std::to_string(height) +
                       " is out of range 1.." + std::to_string(config::max_image_side));
  }
}

FigureFormat parse_figure_format(const std::string& name) {
  if (name == "png") return FigureFormat::png;
  if (name == "svg") return FigureFormat::svg;
  if (name == "pdf") return FigureFormat::pdf;
  throw InvalidInput("unknown figure format '" + name + "' (png, svg, pdf)");
}

const char* extension_of(FigureFormat format) {
  switch (format) {
    case FigureFormat::svg: return "svg";
    case FigureFormat::pdf: return "pdf";
    case FigureFormat::png: break;
  }
  return "png";
}

FigureFormat figure_format(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "png" || ext == "svg" || ext == "pdf") return parse_figure_format(ext);
  throw InvalidInput(path + ": the figure format follows the file name, which must end in .png, .svg or .pdf");
}

void write_scene(const std::string& path, const Scene& scene, int supersample, double dpi) {
  switch (figure_format(path)) {
    case FigureFormat::png: write_png(path, draw_png(scene, supersample)); return;
    case FigureFormat::svg: io::write_output(path, draw_svg(scene, dpi)); return;
    case FigureFormat::pdf: io::write_output(path, draw_pdf(scene, dpi)); return;
  }
}

}  // namespace hovcov::render
