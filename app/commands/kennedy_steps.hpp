#pragma once
// Kennedy's construction revealed step by step, as on the board (`kinviz figure SCENE --steps`
// for a scene with graphical.instant_centres): the primary centres first, then one secondary
// centre per step with the two Kennedy lines that find it, each step with its caption. As a PDF,
// one page per step (the mechanism beside the circle diagram, for a beamer slide to uncover page
// by page); as a PNG or SVG, one figure of panels, one per step.

#include <filesystem>
#include <string>
#include <vector>

#include "app/commands/figure_output.hpp"
#include "kinematics/graphical/kennedy_construction.hpp"
#include "kinematics/multibody/data.hpp"
#include "kinematics/scene/scene.hpp"
#include "render/compose/composition.hpp"
#include "render/view/view_options.hpp"

namespace kinviz {

/// The caption of step `step` of `k` (0: the primary centres; s: the s-th centre found and the
/// two lines it is found from), in plain text with the label markup's subscripts (I_13).
std::string kennedyStepCaption(const Scene& scene, const KennedyConstruction& k, int step);

/// The pages of the steps (0: the primary centres, then one per secondary centre), each a
/// finished composition of view's size: the mechanism (framed once, on the whole construction)
/// beside the circle diagram, the step's caption under both.
std::vector<render::Composition> kennedyStepPages(const Scene& scene, const Data& data,
                                                  const render::ViewOptions& view);

/// Writes the steps of the construction at `data` to `path` in `format` (view: size, scale,
/// theme of the whole output). Returns the number of steps drawn (pages or panels).
int writeKennedySteps(const std::filesystem::path& path, const Scene& scene, const Data& data,
                      const render::ViewOptions& view, FigureFormat format, double dpi,
                      render::SvgText svg_text);

}  // namespace kinviz
