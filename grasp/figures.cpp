#include "grasp/figures.h"

#include <algorithm>
#include <cmath>

#include "grasp/segment_errors.h"
#include "htkio/base/strings.h"

namespace ghtk::grasp {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char ch : s) switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  return out;
}

namespace {

const char* colour_of(const std::string& label) {
  switch (kind_of(label)) {
    case LabelKind::Silence: return "#000000";
    case LabelKind::Garbage: return "#1f4fd6";
    case LabelKind::Release: return "#1a9a2e";
    case LabelKind::Grasp: break;
  }
  return "#d62020";
}

std::string svg_open(int w, int h) {
  return strf("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
              "viewBox=\"0 0 %d %d\" font-family=\"sans-serif\">\n"
              "<rect width=\"%d\" height=\"%d\" fill=\"#ffffff\"/>\n",
              w, h, w, h, w, h);
}

const char* colour_of(ErrorKind k) {
  switch (k) {
    case ErrorKind::Bound: return "#f5b400";
    case ErrorKind::Insertion: return "#ff6a00";
    case ErrorKind::WrongLabel: return "#e0119d";
  }
  return "#000000";
}

// Time axis of a segmentation figure: frame to x.
struct TimeAxis {
  int left;
  double px;  // pixels per frame
  double x(int frame) const { return left + frame * px; }
};

// One panel of traces: each channel a polyline, values from lo to hi over
// the panel's height.
std::string trace_panel(const TimeAxis& t, int y0, int h, double lo, double hi,
                        const std::vector<std::vector<float>>& rows, const std::string& name,
                        const std::string& unit) {
  static const char* palette[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02",
                                  "#a6761d", "#666666", "#1f78b4", "#b2df8a", "#fb9a99", "#cab2d6"};
  auto y = [&](double v) { return y0 + h - h * (std::clamp(v, lo, hi) - lo) / (hi - lo); };
  std::string svg =
      strf("<rect x=\"%d\" y=\"%d\" width=\"%.1f\" height=\"%d\" fill=\"#fafafa\" stroke=\"#ccc\"/>\n",
           t.left, y0, t.x(static_cast<int>(rows.size())) - t.left, h);
  svg += strf("<text x=\"10\" y=\"%d\" font-size=\"12\">%s</text>"
              "<text x=\"10\" y=\"%d\" font-size=\"10\" fill=\"#555\">%s</text>\n",
              y0 + h / 2, xml_escape(name).c_str(), y0 + h / 2 + 14, xml_escape(unit).c_str());
  size_t channels = rows.empty() ? 0 : rows[0].size();
  for (size_t c = 0; c < channels; ++c) {
    svg += strf("<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"0.8\" points=\"", palette[c % 12]);
    for (size_t f = 0; f < rows.size(); ++f)
      svg += strf("%.1f,%.1f ", t.x(static_cast<int>(f)), y(rows[f][c]));
    svg += "\"/>\n";
  }
  return svg;
}

std::string maximum_line(const TimeAxis& t, int y0, int h, double hi, const std::vector<float>& v) {
  std::string svg = "<polyline fill=\"none\" stroke=\"#000\" stroke-width=\"1.6\" points=\"";
  for (size_t f = 0; f < v.size(); ++f)
    svg += strf("%.1f,%.1f ", t.x(static_cast<int>(f)), y0 + h - h * std::clamp(v[f] / hi, 0.0, 1.0));
  return svg + "\"/>\n";
}

std::string legend_box(int x, int y, const char* fill, const char* text) {
  return strf("<rect x=\"%d\" y=\"%d\" width=\"12\" height=\"12\" fill=\"%s\"/>"
              "<text x=\"%d\" y=\"%d\" font-size=\"11\">%s</text>\n",
              x, y, fill, x + 16, y + 11, text);
}

}  // namespace

std::string segmentation_svg(const std::string& title, const std::vector<SegmentationBar>& bars,
                             const DemoTraces* traces) {
  const int left = 230, right = 20, pitch = 62, bar_h = 18, width = 1100, panel_h = 110;
  int frames = 1;
  for (const auto& b : bars)
    for (const auto& s : b.segments) frames = std::max(frames, s.end);
  const TimeAxis t{left, double(width - left - right) / frames};
  const int panels_top = 56;
  const int top = traces ? panels_top + 2 * (panel_h + 14) : panels_top;
  const int height = top + pitch * static_cast<int>(bars.size()) + 44;
  std::string svg = svg_open(width, height);
  svg += strf("<text x=\"10\" y=\"22\" font-size=\"15\" font-weight=\"bold\">%s</text>\n",
              xml_escape(title).c_str());
  if (traces) {
    svg += trace_panel(t, panels_top, panel_h, -0.5, 2.0, traces->angles, "16 joint angles", "-0.5 to 2 rad");
    int y1 = panels_top + panel_h + 14;
    svg += trace_panel(t, y1, panel_h, 0.0, 60.0, traces->tactile, "16 tactile sensors",
                       "0-60 psi; black: maximum");
    svg += maximum_line(t, y1, panel_h, 60.0, traces->maximum);
  }
  for (size_t i = 0; i < bars.size(); ++i) {
    int y = top + pitch * static_cast<int>(i) + 24;
    svg += strf("<text x=\"10\" y=\"%d\" font-size=\"12\">%s</text>\n", y + 13,
                xml_escape(bars[i].name).c_str());
    for (const Segment& s : bars[i].segments) {
      double x = t.x(s.start), w = std::max(0.5, (s.end - s.start) * t.px);
      svg += strf("<rect x=\"%.1f\" y=\"%d\" width=\"%.1f\" height=\"%d\" fill=\"%s\">"
                  "<title>%s %.2f-%.2f s</title></rect>\n",
                  x, y, w, bar_h, colour_of(s.label), xml_escape(s.label).c_str(),
                  s.start / 100.0, s.end / 100.0);
      if (kind_of(s.label) == LabelKind::Grasp)
        svg += strf("<text x=\"%.1f\" y=\"%d\" font-size=\"11\" text-anchor=\"middle\">%s</text>\n",
                    x + w / 2, y - 4, xml_escape(s.label).c_str());
    }
    if (i == 0) continue;
    for (const ErrorMark& m : error_marks(bars[0].segments, bars[i].segments))
      svg += strf("<rect x=\"%.1f\" y=\"%d\" width=\"%.1f\" height=\"7\" fill=\"%s\"/>\n", t.x(m.start),
                  y + bar_h + 2, std::max(0.5, (m.end - m.start) * t.px), colour_of(m.kind));
  }
  // The reference's grasp boundaries, through the traces and every bar.
  int bottom = top + pitch * static_cast<int>(bars.size()) + 4;
  if (!bars.empty())
    for (const Segment& s : bars[0].segments)
      if (kind_of(s.label) == LabelKind::Grasp)
        for (int f : {s.start, s.end})
          svg += strf("<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#d62020\" "
                      "stroke-width=\"0.8\" stroke-dasharray=\"3,3\"/>\n",
                      t.x(f), panels_top, t.x(f), bottom);
  // Seconds axis.
  int axis_y = bottom + 4;
  svg += strf("<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"#444\"/>\n", left, axis_y,
              width - right, axis_y);
  for (int sec = 0; sec * 100 <= frames; ++sec) {
    double x = t.x(sec * 100);
    svg += strf("<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#444\"/>"
                "<text x=\"%.1f\" y=\"%d\" font-size=\"10\" text-anchor=\"middle\">%d s</text>\n",
                x, axis_y, x, axis_y + 4, x, axis_y + 16, sec);
  }
  // Legend: the labels, then the error marks.
  const char* labels[][2] = {{"silence", "SIL"}, {"grasp", "PoS"}, {"release", "REL"}, {"garbage", "GARB"}};
  for (int k = 0; k < 4; ++k) svg += legend_box(width - 700 + 75 * k, 8, colour_of(labels[k][1]), labels[k][0]);
  svg += legend_box(width - 700, 28, colour_of(ErrorKind::Bound), "misplaced bound");
  svg += legend_box(width - 580, 28, colour_of(ErrorKind::Insertion), "insertion");
  svg += legend_box(width - 490, 28, colour_of(ErrorKind::WrongLabel), "wrong label");
  svg += strf("<line x1=\"%d\" y1=\"34\" x2=\"%d\" y2=\"34\" stroke=\"#d62020\" stroke-dasharray=\"3,3\"/>"
              "<text x=\"%d\" y=\"39\" font-size=\"11\">reference grasp bounds</text>\n",
              width - 390, width - 370, width - 365);
  return svg + "</svg>\n";
}

std::string confusion_svg(const std::string& title, const Confusion& c) {
  const int cell = 30, left = 60, top = 80, legend_h = 60;
  const int ncols = static_cast<int>(c.columns.size()) + 1;  // + Del
  const int nrows = static_cast<int>(c.rows.size()) + 1;     // + Ins
  const int width = std::max(left + cell * ncols + 20, 560);
  const int height = top + cell * nrows + 20 + legend_h;
  // The errors' scale: the largest error count of the matrix.
  int most = 1;
  for (size_t r = 0; r < c.rows.size(); ++r) {
    most = std::max(most, c.deletions[r]);
    for (size_t k = 0; k < c.columns.size(); ++k)
      if (c.columns[k] != c.rows[r]) most = std::max(most, c.counts[r][k]);
  }
  for (int v : c.insertions) most = std::max(most, v);
  auto green = [](double share) {
    int g = static_cast<int>(std::lround(255 - 155 * std::clamp(share, 0.0, 1.0)));
    return strf("rgb(%d,%d,%d)", g, 200 + (g - 100) * 55 / 155, g);
  };
  auto red = [&](int count) {
    double e = std::clamp(double(count) / most, 0.0, 1.0);
    int v = static_cast<int>(std::lround(235 * (1.0 - e)));
    return count ? strf("rgb(255,%d,%d)", v, v) : std::string("#ffffff");
  };
  std::string svg = svg_open(width, height);
  svg += strf("<text x=\"10\" y=\"20\" font-size=\"14\" font-weight=\"bold\">%s</text>\n",
              xml_escape(title).c_str());
  auto column_label = [&](int k, const std::string& name) {
    double x = left + cell * k + cell / 2.0;
    svg += strf("<text x=\"%.1f\" y=\"%d\" font-size=\"11\" transform=\"rotate(-60 %.1f %d)\">%s</text>\n",
                x, top - 6, x, top - 6, xml_escape(name).c_str());
  };
  auto row_label = [&](int r, const std::string& name) {
    svg += strf("<text x=\"%d\" y=\"%d\" font-size=\"11\" text-anchor=\"end\">%s</text>\n",
                left - 6, top + cell * r + cell / 2 + 4, xml_escape(name).c_str());
  };
  auto put = [&](int r, int k, int count, const std::string& fill, bool dark) {
    svg += strf("<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"%s\" stroke=\"#ccc\"/>\n",
                left + cell * k, top + cell * r, cell, cell, fill.c_str());
    if (count)
      svg += strf("<text x=\"%d\" y=\"%d\" font-size=\"10\" text-anchor=\"middle\" fill=\"%s\">%d</text>\n",
                  left + cell * k + cell / 2, top + cell * r + cell / 2 + 4, dark ? "#ffffff" : "#000000",
                  count);
  };
  for (int k = 0; k + 1 < ncols; ++k) column_label(k, c.columns[k]);
  column_label(ncols - 1, "Del");
  for (int r = 0; r + 1 < nrows; ++r) {
    row_label(r, c.rows[r]);
    int total = c.deletions[r];
    for (int v : c.counts[r]) total += v;
    for (int k = 0; k + 1 < ncols; ++k) {
      int n = c.counts[r][k];
      if (c.columns[k] == c.rows[r]) put(r, k, n, green(total ? double(n) / total : 0.0), false);
      else put(r, k, n, red(n), 2 * n > most);
    }
    put(r, ncols - 1, c.deletions[r], red(c.deletions[r]), 2 * c.deletions[r] > most);
  }
  row_label(nrows - 1, "Ins");
  for (int k = 0; k + 1 < ncols; ++k) put(nrows - 1, k, c.insertions[k], red(c.insertions[k]), 2 * c.insertions[k] > most);
  // Legend: the two scales.
  int ly = top + cell * nrows + 20;
  const int steps = 5, sw = 22;
  svg += strf("<text x=\"10\" y=\"%d\" font-size=\"11\">correct (share of the row)</text>\n", ly + 12);
  svg += strf("<text x=\"290\" y=\"%d\" font-size=\"11\">errors (count)</text>\n", ly + 12);
  for (int i = 0; i < steps; ++i) {
    double f = double(i + 1) / steps;
    svg += strf("<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"12\" fill=\"%s\" stroke=\"#ccc\"/>"
                "<text x=\"%d\" y=\"%d\" font-size=\"9\" text-anchor=\"middle\">%d%%</text>\n",
                10 + sw * i, ly + 18, sw, green(f).c_str(), 10 + sw * i + sw / 2, ly + 42,
                static_cast<int>(std::lround(100 * f)));
    int n = std::max(1, static_cast<int>(std::lround(most * f)));
    svg += strf("<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"12\" fill=\"%s\" stroke=\"#ccc\"/>"
                "<text x=\"%d\" y=\"%d\" font-size=\"9\" text-anchor=\"middle\">%d</text>\n",
                290 + sw * i, ly + 18, sw, red(n).c_str(), 290 + sw * i + sw / 2, ly + 42, n);
  }
  return svg + "</svg>\n";
}

}  // namespace ghtk::grasp
