#include "render/plot/plot_picture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/plot/plot_clip.hpp"
#include "render/plot/plot_ticks.hpp"
#include "render/text/font.hpp"
#include "render/text/label_markup.hpp"
#include "render/text/text_layout.hpp"

namespace kinviz::render {

namespace {

// Sizes in pixels at scale 1.
constexpr float kTitlePx = 24.0f;
constexpr float kTickPx = 16.0f;
constexpr float kLabelPx = 18.0f;
constexpr float kPadPx = 16.0f;
// A title centred in its band keeps at least this from either edge (the least margin of the
// axes' frame at the right), so that a long title set smaller to fit does not end at the edge.
constexpr float kTitleMarginPx = 1.5f * kPadPx;
constexpr float kTickGapPx = 8.0f;
constexpr float kLegendLinePx = 30.0f;
constexpr float kLegendGapPx = 22.0f;
constexpr float kSeriesWidthPx = 2.5f;
// A plot shorter than kFullHeightPx (a plot panel under the picture) is "short": its texts,
// margins and legend are set smaller, in proportion to its height down to kMinTextFactor, the
// margins above and below are halved, and its title moves from a band of its own to the
// legend's first row, so that the data area keeps most of the height.
constexpr float kFullHeightPx = 400.0f;
constexpr float kMinTextFactor = 0.85f;

const FontSet& fonts() {
  static const FontSet set;
  return set;
}

float textWidth(const std::vector<TextSpan>& spans, float size_px) {
  return layoutText(spans, size_px, Align::Left, fonts()).width;
}

// A tick label as drawn: the typographic minus sign (U+2212) for '-' before a number.
std::string typeset(const std::string& label) {
  std::string out;
  for (std::size_t i = 0; i < label.size(); ++i) {
    const bool minus = label[i] == '-' && (i == 0 || label[i - 1] != 'e');
    out += minus ? std::string("\u2212") : std::string(1, label[i]);
  }
  return out;
}

std::vector<TextSpan> plain(const std::string& s) {
  TextSpan span;
  span.text = s;
  return {span};
}

// A quantity over its unit as ISO 80000-1 labels an axis: "t / s", "τ₁ / (N·m)" (a unit of
// several symbols in parentheses; brackets would mean "the unit of"), the unit upright serif.
std::vector<TextSpan> withUnit(const std::string& markup, const std::string& unit) {
  std::vector<TextSpan> spans = parseLabel(markup);
  if (unit.empty()) return spans;
  const bool compound = unit.find_first_of(" */^") != std::string::npos ||
                        unit.find("\u00b2") != std::string::npos ||
                        unit.find("\u00b3") != std::string::npos;
  TextSpan over;
  over.text = compound ? " / (" : " / ";
  over.serif = true;
  spans.push_back(over);
  for (TextSpan& u : unitText(unit)) spans.push_back(std::move(u));
  if (compound) {
    over.text = ")";
    spans.push_back(over);
  }
  return spans;
}

struct Builder {
  DrawList list;
  float H = 0;

  Eigen::Vector3f at(float x, float y) const { return {x, H - y, 0.0f}; }
  void line(std::vector<Eigen::Vector2f> pts, const Color& c, float width_px) {
    Polyline p;
    for (const Eigen::Vector2f& q : pts) p.points.push_back(at(q.x(), q.y()));
    p.color = c;
    p.width_px = width_px;
    p.on_top = true;
    list.polylines.push_back(std::move(p));
  }
  void text(std::vector<TextSpan> spans, float x, float y, float size_px, Align align,
            const Color& c) {
    Text t;
    t.spans = std::move(spans);
    t.anchor = {x, y, 0.0f};
    t.screen_space = true;
    t.size_px = size_px;
    t.color = c;
    t.halo = false;
    t.align = align;
    list.texts.push_back(std::move(t));
  }
};

void range(const std::vector<double>& v, double& lo, double& hi) {
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
}

// The spans of an axis label: the author's markup (none for "") or the default.
std::vector<TextSpan> axisLabel(const PlotAxisChoice& choice, std::vector<TextSpan> fallback) {
  if (!choice.label) return fallback;
  if (choice.label->empty()) return {};
  return parseLabel(*choice.label);
}

// The factor that sets text `width` wide into `room` (1 when it fits).
float fitFactor(float width, float room) {
  return width > room && width > 0.0f ? std::max(room, 0.0f) / width : 1.0f;
}

}  // namespace

Color seriesColor(Theme theme, int k) {
  const Palette& p = palette(theme);
  const Color colors[] = {p.relative_velocity,
                          p.velocity,
                          p.angular_velocity,
                          p.acceleration,
                          p.icr,
                          p.position,
                          p.axis_y,
                          p.trace};
  return colors[k % 8];
}

DrawList plotDrawList(const PlotModel& model, const PlotStyle& style, PlotArea* area_out) {
  const Palette& pal = palette(style.theme);
  const bool short_plot = float(style.height) < kFullHeightPx * style.scale;
  // f: texts' sizes in pixels at scale 1 (the renderer multiplies them by the list's scale);
  // s: everything laid out here, in output pixels.
  const float f =
      std::clamp(float(style.height) / (kFullHeightPx * style.scale), kMinTextFactor, 1.0f);
  const float s = style.scale * f;
  const float tick_px = kTickPx * f, label_px = kLabelPx * f;
  const float vpad = short_plot ? 0.5f * kPadPx : kPadPx;  // above the title, below the x label
  Builder b;
  b.H = float(style.height);
  DrawList& list = b.list;
  list.width = style.width;
  list.height = style.height;
  list.scale = style.scale;
  list.background = pal.background;
  list.transparent = style.transparent;
  list.camera.projection = Projection::Orthographic;
  list.camera.target = {0.5f * float(style.width), 0.5f * float(style.height), 0.0f};
  list.camera.eye = list.camera.target + Eigen::Vector3f(0, 0, 10);
  list.camera.up = {0, 1, 0};
  list.camera.half_height = 0.5f * float(style.height);
  list.camera.near_plane = 0.1f;
  list.camera.far_plane = 100.0f;

  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  range(model.x.values, xlo, xhi);
  for (const PlotQuantity& q : model.y) range(q.values, ylo, yhi);
  if (!(xlo <= xhi) || !(ylo <= yhi))
    throw std::invalid_argument("plot: no finite value to draw in the chosen time range");
  // A range the author chose replaces the data's.
  if (model.x_axis.range) {
    xlo = model.x_axis.range->lo;
    xhi = model.x_axis.range->hi;
  }
  if (model.y_axis.range) {
    ylo = model.y_axis.range->lo;
    yhi = model.y_axis.range->hi;
  }
  // The ladders of the ticks: angles in degrees or (over a few multiples of pi/2) radians
  // climb their own (plot_ticks.hpp); the y axis only when every series has the same unit.
  bool same_unit = true;
  for (const PlotQuantity& q : model.y) same_unit = same_unit && q.unit == model.y[0].unit;
  const TickScale xscale = tickScaleFor(model.x.unit, xlo, xhi, false);
  const TickScale yscale =
      same_unit ? tickScaleFor(model.y[0].unit, ylo, yhi, !model.y_axis.range.has_value())
                : TickScale::Decimal;
  // First x ticks: only for the right margin (half the last label) before the layout is known.
  // The x axis ends at the data (or at the chosen range), its ticks inside it.
  const AxisTicks xt0 = exactTicks(xlo, xhi, 8, xscale);
  // Labels: the y axis names the quantity when there is one (or the shared unit), the legend
  // names each series when there are several (with its unit when the units differ); the
  // author's labels replace the axes' names.
  std::vector<TextSpan> ylabel_default;
  if (model.y.size() == 1) {
    ylabel_default = withUnit(model.y[0].markup, model.y[0].unit);
  } else if (same_unit && !model.y[0].unit.empty()) {
    ylabel_default = unitText(model.y[0].unit);  // the unit the series share
  }
  const std::vector<TextSpan> ylabel = axisLabel(model.y_axis, std::move(ylabel_default));
  const std::vector<TextSpan> xlabel =
      axisLabel(model.x_axis, withUnit(model.x.markup, model.x.unit));

  // Margins from the text sizes.
  float xtick_w = 0;
  for (const std::string& l : xt0.labels)
    xtick_w = std::max(xtick_w, textWidth(plain(typeset(l)), kTickPx * s));
  const float last_xtick_w = textWidth(plain(typeset(xt0.labels.back())), kTickPx * s);
  PlotArea a;
  a.x1 = float(style.width) - std::max(kPadPx * 1.5f * s, 0.5f * last_xtick_w + kPadPx * s);
  const float row_h = 1.5f * kLabelPx * s;
  // Legend entries, right-aligned in rows under the title; the y label at the left of row 1.
  // An entry wider than a row is set smaller to fit in it.
  struct Entry {
    std::vector<TextSpan> spans;
    float width;
    int series;
    float fit = 1.0f;
  };
  const float row_room = a.x1 - kPadPx * s;
  std::vector<Entry> entries;
  if (model.y.size() > 1) {
    for (std::size_t i = 0; i < model.y.size(); ++i) {
      std::vector<TextSpan> spans =
          same_unit ? parseLabel(model.y[i].markup) : withUnit(model.y[i].markup, model.y[i].unit);
      const float line_w = (kLegendLinePx + 8) * s, text_w = textWidth(spans, kLabelPx * s);
      const float fit = fitFactor(text_w, row_room - line_w);
      entries.push_back({std::move(spans), line_w + text_w * fit, int(i), fit});
    }
  }
  std::vector<TextSpan> title = plain(model.title);
  title.front().bold = true;
  // A short plot's title is label-sized at the left end of the legend's first row (before the y
  // label) when it fits there with the y label and the first entry; otherwise, and in a plot
  // that is not short, the title is centred in a band of its own. A title wider than the image
  // is set smaller to fit, kTitleMarginPx from either edge.
  const float title_room = float(style.width) - 2 * kTitleMarginPx * s;
  const float ylabel_w0 = ylabel.empty() ? 0.0f : textWidth(ylabel, kLabelPx * s);
  const float row_title_w = std::min(textWidth(title, kLabelPx * s), title_room);
  const bool title_in_row =
      short_plot && kPadPx * s + row_title_w + kLegendGapPx * s + ylabel_w0 + kLegendGapPx * s +
                            (entries.empty() ? 0.0f : entries.front().width) <=
                        a.x1;
  // A title that would have to be set at less than 80 % of its size to fit (a narrow plot panel
  // beside the picture) is broken at the space that makes its longer line shortest, then set
  // smaller if still too wide. A short plot keeps its height for the data: it sets a long title
  // smaller down to 60 % of its size, and below that breaks it into two label-sized lines.
  const float full_title_w = textWidth(title, (title_in_row ? kLabelPx : kTitlePx) * s);
  const bool wrap = !title_in_row && full_title_w * (short_plot ? 0.6f : 0.8f) > title_room;
  const float title_size = title_in_row || (wrap && short_plot) ? kLabelPx : kTitlePx;
  std::vector<std::vector<TextSpan>> title_lines = {title};
  if (wrap) {
    float best = textWidth(title, title_size * s);
    for (std::size_t k = model.title.find(' '); k != std::string::npos;
         k = model.title.find(' ', k + 1)) {
      std::vector<TextSpan> a = plain(model.title.substr(0, k)),
                            c = plain(model.title.substr(k + 1));
      a.front().bold = c.front().bold = true;
      const float w = std::max(textWidth(a, title_size * s), textWidth(c, title_size * s));
      if (w < best) {
        best = w;
        title_lines = {a, c};
      }
    }
  }
  float title_w0 = 0;
  for (const std::vector<TextSpan>& line : title_lines)
    title_w0 = std::max(title_w0, textWidth(line, title_size * s));
  const float title_fit = fitFactor(title_w0, title_room);
  const float title_px = title_size * f * title_fit;
  const float title_w = title_w0 * title_fit;
  const float title_line_h = 1.2f * title_size * s * title_fit;
  const float title_base = (vpad + 0.8f * title_size) * s;
  // The baseline of the title's last line.
  const float title_last = title_base + float(title_lines.size() - 1) * title_line_h;
  const float ylabel_x = kPadPx * s + (title_in_row ? title_w + kLegendGapPx * s : 0.0f);
  // The y label (an author's may be long) is set smaller when it does not fit before the right
  // end of the legend's rows.
  const float ylabel_fit = fitFactor(ylabel_w0, a.x1 - ylabel_x);
  const float ylabel_w = ylabel_w0 * ylabel_fit;
  const float row1_left = ylabel_x + ylabel_w + kLegendGapPx * s;
  std::vector<int> entry_row(entries.size(), 0);
  std::vector<float> entry_x(entries.size(), 0);
  int rows = 1;
  {
    // Fill rows from the left end of the space, then right-align each row at a.x1; an entry
    // that does not fit beside the y label starts the second row.
    std::vector<std::vector<int>> row_items(1);
    float used = 0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const float left = rows == 1 ? row1_left : kPadPx * s;
      const float avail = a.x1 - left;
      const float need = used + (used > 0 ? kLegendGapPx * s : 0) + entries[i].width;
      if ((used > 0 || rows == 1) && need > avail) {
        row_items.emplace_back();
        ++rows;
        used = 0;
      }
      used += (used > 0 ? kLegendGapPx * s : 0) + entries[i].width;
      row_items.back().push_back(int(i));
      entry_row[i] = rows - 1;
    }
    for (const std::vector<int>& items : row_items) {
      float total = 0;
      for (int i : items) total += entries[std::size_t(i)].width;
      total += kLegendGapPx * s * float(std::max<std::size_t>(items.size(), 1) - 1);
      float x = a.x1 - total;
      for (int i : items) {
        entry_x[std::size_t(i)] = x;
        x += entries[std::size_t(i)].width + kLegendGapPx * s;
      }
    }
  }
  const float row1_base = title_in_row ? title_base : title_last + 0.5f * kTitlePx * s + row_h;
  a.y0 = row1_base + float(rows - 1) * row_h + 0.9f * kLabelPx * s;
  // Below the area: the tick labels, then the x label (none: the space is the data's).
  a.y1 = float(style.height) -
         (xlabel.empty() ? vpad + kTickGapPx + 1.2f * kTickPx
                         : vpad + kTickGapPx + 1.0f * kTickPx + 0.6f * kLabelPx + 1.0f * kLabelPx) *
             s;
  // Ticks as dense as the axis lengths allow (at most 8): y labels 2.2 text heights apart,
  // x labels at least 2.5 text heights apart beyond their width.
  const int y_max = std::clamp(int((a.y1 - a.y0) / (2.2f * kTickPx * s)) + 1, 3, 8);
  AxisTicks yt =
      model.y_axis.range ? exactTicks(ylo, yhi, y_max, yscale) : niceTicks(ylo, yhi, y_max, yscale);
  float ytick_w = 0;
  for (const std::string& l : yt.labels)
    ytick_w = std::max(ytick_w, textWidth(plain(typeset(l)), kTickPx * s));
  a.x0 = (kPadPx + kTickGapPx) * s + ytick_w + 6 * s;
  const int x_max = std::clamp(int((a.x1 - a.x0) / (xtick_w + 2.5f * kTickPx * s)) + 1, 3, 8);
  AxisTicks xt = exactTicks(xlo, xhi, x_max, xscale);
  // Lengths against lengths (a coupler curve, a path): one metre is as long on both axes, the
  // axis with room to spare (and no range of the author's) spans more than the data.
  bool equal = !model.x_is_time && model.x.unit == "m";
  for (const PlotQuantity& q : model.y) equal = equal && q.unit == "m";
  if (equal) {
    const double ppx = (a.x1 - a.x0) / (xt.hi - xt.lo), ppy = (a.y1 - a.y0) / (yt.hi - yt.lo);
    if (ppx > ppy) {
      const double half = 0.5 * (a.x1 - a.x0) / ppy, mid = 0.5 * (xt.lo + xt.hi);
      if (!model.x_axis.range) xt = exactTicks(mid - half, mid + half, x_max);
    } else if (!model.y_axis.range) {
      const double half = 0.5 * (a.y1 - a.y0) / ppx, mid = 0.5 * (yt.lo + yt.hi);
      yt = exactTicks(mid - half, mid + half, y_max);
    }
  }
  a.xlo = xt.lo;
  a.xhi = xt.hi;
  a.ylo = yt.lo;
  a.yhi = yt.hi;

  // Grid, zero lines, frame.
  for (double v : xt.values)
    b.line({{a.px(v), a.y0}, {a.px(v), a.y1}}, v == 0.0 ? pal.grid_axis : pal.grid, 1.0f);
  for (double v : yt.values)
    b.line({{a.x0, a.py(v)}, {a.x1, a.py(v)}}, v == 0.0 ? pal.grid_axis : pal.grid, 1.0f);
  b.line({{a.x0, a.y0}, {a.x1, a.y0}, {a.x1, a.y1}, {a.x0, a.y1}, {a.x0, a.y0}}, pal.grid_axis,
         1.5f);

  // Series: one polyline per run of finite values inside the axes.
  for (std::size_t i = 0; i < model.y.size(); ++i) {
    const Color c = seriesColor(style.theme, int(i));
    for (const std::vector<Eigen::Vector2d>& run :
         clipSeries(model.x.values, model.y[i].values, {a.xlo, a.xhi, a.ylo, a.yhi})) {
      std::vector<Eigen::Vector2f> pts;
      pts.reserve(run.size());
      for (const Eigen::Vector2d& p : run) pts.push_back({a.px(p.x()), a.py(p.y())});
      b.line(std::move(pts), c, kSeriesWidthPx);
    }
  }

  // Tick labels.
  for (std::size_t k = 0; k < xt.values.size(); ++k)
    b.text(plain(typeset(xt.labels[k])), a.px(xt.values[k]),
           a.y1 + (kTickGapPx + 0.8f * kTickPx) * s, tick_px, Align::Center, pal.text);
  for (std::size_t k = 0; k < yt.values.size(); ++k)
    b.text(plain(typeset(yt.labels[k])), a.x0 - kTickGapPx * s,
           a.py(yt.values[k]) + 0.36f * kTickPx * s, tick_px, Align::Right, pal.text);
  // Axis labels (the x label centred under the area, set smaller when it would come nearer an
  // edge than the margin), title, legend.
  if (!xlabel.empty()) {
    const float mid = 0.5f * (a.x0 + a.x1);
    const float room = 2.0f * std::min(mid - kPadPx * s, float(style.width) - kPadPx * s - mid);
    b.text(xlabel, mid,
           a.y1 + (kTickGapPx + 1.0f * kTickPx + 0.6f * kLabelPx + 0.8f * kLabelPx) * s,
           label_px * fitFactor(textWidth(xlabel, kLabelPx * s), room), Align::Center, pal.text);
  }
  if (!ylabel.empty())
    b.text(ylabel, ylabel_x, row1_base, label_px * ylabel_fit, Align::Left, pal.text);
  if (title_in_row) {
    b.text(title, kPadPx * s, title_base, title_px, Align::Left, pal.text);
  } else {
    for (std::size_t k = 0; k < title_lines.size(); ++k)
      b.text(title_lines[k], 0.5f * float(style.width), title_base + float(k) * title_line_h,
             title_px, Align::Center, pal.text);
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const float base = row1_base + float(entry_row[i]) * row_h;
    const float mid = base - 0.35f * kLabelPx * s;
    const float x = entry_x[i];
    b.line({{x, mid}, {x + kLegendLinePx * s, mid}}, seriesColor(style.theme, entries[i].series),
           kSeriesWidthPx);
    b.text(entries[i].spans, x + (kLegendLinePx + 8) * s, base, label_px * entries[i].fit,
           Align::Left, pal.text);
  }
  if (area_out) *area_out = a;
  return std::move(b.list);
}

}  // namespace kinviz::render
