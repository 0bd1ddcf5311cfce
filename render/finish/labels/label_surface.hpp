#pragma once
// Labels that suit what is under them. The theme's halo is the background's colour: on the
// background it cuts the lines under the text and cannot be seen. Over a body it would be a
// patch of background around the text (a dark halo on a light disc on the dark theme, a white
// one on a grey disc on the light theme). A label that lies wholly on one opaque surface (the
// topmost opaque shaded face under each of nine points of its box and halo)
// gets a halo of that surface's colour instead, which cuts lines over the body and cannot be
// seen on it (when other solids cross the box, a bar over a disc, the solid under most of it, its
// faces there averaged), and, when its colour does not stand out from the surface (a WCAG contrast
// ratio below kSurfaceTextContrast), its colour moved towards black or white, keeping its hue,
// until it does. The text is judged against every face it covers, not their average (a label
// over a box's light top and dark side would stand out from the mid-tone average and be pale on
// the top): the worst case decides, and where no colour stands out from all of them (a light
// face beside a dark one) the label keeps the theme's halo and colour, which carry it. A label
// mostly on solids but not wholly (across a disc's edge) or on no one solid, where the theme's halo
// would show as a patch on them (a contrast ratio above kHaloPatchContrast: a dark halo on a light
// disc), keeps the theme's halo colour as the thin outline of a transparent picture
// (label_halo.hpp): it still separates the text from the body and the lines, without a patch of
// background on the body. A label mostly on the background (a link bar across it) keeps the theme's
// halo, which cuts the bar. Part of the finishing pass; both backends draw what it decides.

#include <optional>
#include <vector>

#include "render/draw_list/draw_list.hpp"
#include "render/solids/solid_polygons.hpp"

namespace kinviz::render {

/// The contrast ratio a label keeps against the surface under it.
inline constexpr float kSurfaceTextContrast = 4.5f;

/// WCAG contrast ratio (1 .. 21) of two opaque sRGB colours.
float contrastRatio(const Color& a, const Color& b);

/// The colour of the opaque surface under most of the box, when solids cover all of it, or
/// nothing (faces: back to front).
std::optional<Color> surfaceUnder(const Box2& box, const std::vector<ShadedPolygon>& faces);

/// What a label on a surface lies on: `mean`, the colour surfaceUnder gives (the solid under
/// most of the box, its faces there averaged: the halo that hides on it), and `faces`, the
/// colour of every face of that solid the nine points of the box are on, once each (a box's top
/// and its side), and of another solid's where it is under three points or more (the end of a
/// label on a stem over the disc beside it): what the text must stand out from, each one. A
/// thinner solid across the box (a bar over a disc) is not among them: the halo cuts it.
struct SurfaceFaces {
  Color mean{};
  std::vector<Color> faces{};
};
/// The surface under the box with its faces, when solids cover all of it, or nothing.
std::optional<SurfaceFaces> surfaceFacesUnder(const Box2& box,
                                              const std::vector<ShadedPolygon>& faces);

/// Above this contrast ratio with the solids under a label the theme's halo shows as a patch.
inline constexpr float kHaloPatchContrast = 3.0f;

/// How many of nine points of the box (corners, edge middles, centre) are on opaque solids;
/// `mean`, when given and some are, gets the mean colour of the solids there.
int pointsOnSolids(const Box2& box, const std::vector<ShadedPolygon>& faces, Color* mean = nullptr);

/// `color` moved towards black or white (hue kept, alpha kept) until its contrast ratio with
/// `surface` is at least `ratio` (or as far as it goes).
Color standOut(const Color& color, const Color& surface, float ratio);

/// `color` moved towards black or towards white (hue and alpha kept), whichever stands out more
/// from the worst of `surfaces` when all the way there (the other when that one never gets
/// there), just until its contrast ratio with every one of `surfaces` is at least `ratio`;
/// `color` itself when it stands out from all already; nothing when neither black nor white
/// does (a light face beside a dark one).
std::optional<Color> standOutOfAll(const Color& color, const std::vector<Color>& surfaces,
                                   float ratio);

/// Suits the finished labels of `list` to the surfaces under them (above). Needs the finished
/// labels; computes the shaded solids only when a label lies on a solid's footprint.
void suitLabelsToSurfaces(DrawList& list);

}  // namespace kinviz::render
