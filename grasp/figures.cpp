#include "grasp/figures.h"

#include <algorithm>
#include <cmath>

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

}  // namespace

std::string segmentation_svg(const std::string& title, const std::vector<SegmentationBar>& bars) {
  const int left = 230, right = 20, top = 40, pitch = 56, bar_h = 18, width = 1100;
  int frames = 1;
  for (const auto& b : bars)
    for (const auto& s : b.segments) frames = std::max(frames, s.end);
  const double px = double(width - left - right) / frames;
  const int height = top + pitch * static_cast<int>(bars.size()) + 40;
  std::string svg = svg_open(width, height);
  svg += strf("<text x=\"10\" y=\"22\" font-size=\"15\" font-weight=\"bold\">%s</text>\n",
              xml_escape(title).c_str());
  for (size_t i = 0; i < bars.size(); ++i) {
    int y = top + pitch * static_cast<int>(i) + 24;
    svg += strf("<text x=\"10\" y=\"%d\" font-size=\"12\">%s</text>\n", y + 13,
                xml_escape(bars[i].name).c_str());
    for (const Segment& s : bars[i].segments) {
      double x = left + s.start * px, w = std::max(0.5, (s.end - s.start) * px);
      svg += strf("<rect x=\"%.1f\" y=\"%d\" width=\"%.1f\" height=\"%d\" fill=\"%s\">"
                  "<title>%s %.2f-%.2f s</title></rect>\n",
                  x, y, w, bar_h, colour_of(s.label), xml_escape(s.label).c_str(),
                  s.start / 100.0, s.end / 100.0);
      if (kind_of(s.label) == LabelKind::Grasp)
        svg += strf("<text x=\"%.1f\" y=\"%d\" font-size=\"11\" text-anchor=\"middle\">%s</text>\n",
                    x + w / 2, y - 4, xml_escape(s.label).c_str());
    }
  }
  // Seconds axis.
  int axis_y = top + pitch * static_cast<int>(bars.size()) + 8;
  svg += strf("<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"#444\"/>\n", left, axis_y,
              width - right, axis_y);
  for (int sec = 0; sec * 100 <= frames; ++sec) {
    double x = left + sec * 100 * px;
    svg += strf("<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#444\"/>"
                "<text x=\"%.1f\" y=\"%d\" font-size=\"10\" text-anchor=\"middle\">%d s</text>\n",
                x, axis_y, x, axis_y + 4, x, axis_y + 16, sec);
  }
  // Legend.
  const char* legend[][2] = {{"silence", "SIL"}, {"grasp", "PoS"}, {"release", "REL"}, {"garbage", "GARB"}};
  for (int k = 0; k < 4; ++k)
    svg += strf("<rect x=\"%d\" y=\"10\" width=\"12\" height=\"12\" fill=\"%s\"/>"
                "<text x=\"%d\" y=\"21\" font-size=\"11\">%s</text>\n",
                width - 330 + 80 * k, colour_of(legend[k][1]), width - 314 + 80 * k, legend[k][0]);
  return svg + "</svg>\n";
}

std::string confusion_svg(const std::string& title, const Confusion& c) {
  const int cell = 30, left = 60, top = 80;
  const int ncols = static_cast<int>(c.columns.size()) + 1;  // + Del
  const int nrows = static_cast<int>(c.rows.size()) + 1;     // + Ins
  const int width = left + cell * ncols + 20, height = top + cell * nrows + 20;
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
  auto put = [&](int r, int k, int count, double share, bool extra) {
    int shade = static_cast<int>(std::lround(255 * (1.0 - std::clamp(share, 0.0, 1.0))));
    std::string fill = extra ? strf("rgb(%d,%d,%d)", 200 + shade / 5, 200 + shade / 5, 200 + shade / 5)
                             : strf("rgb(255,%d,%d)", shade, shade);
    svg += strf("<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"%s\" stroke=\"#ccc\"/>\n",
                left + cell * k, top + cell * r, cell, cell, fill.c_str());
    if (count)
      svg += strf("<text x=\"%d\" y=\"%d\" font-size=\"10\" text-anchor=\"middle\" fill=\"%s\">%d</text>\n",
                  left + cell * k + cell / 2, top + cell * r + cell / 2 + 4,
                  share > 0.6 && !extra ? "#ffffff" : "#000000", count);
  };
  for (int k = 0; k + 1 < ncols; ++k) column_label(k, c.columns[k]);
  column_label(ncols - 1, "Del");
  for (int r = 0; r + 1 < nrows; ++r) {
    row_label(r, c.rows[r]);
    int total = c.deletions[r];
    for (int v : c.counts[r]) total += v;
    for (int k = 0; k + 1 < ncols; ++k)
      put(r, k, c.counts[r][k], total ? double(c.counts[r][k]) / total : 0.0, false);
    put(r, ncols - 1, c.deletions[r], total ? double(c.deletions[r]) / total : 0.0, true);
  }
  row_label(nrows - 1, "Ins");
  int ins_total = 0;
  for (int v : c.insertions) ins_total += v;
  for (int k = 0; k + 1 < ncols; ++k)
    put(nrows - 1, k, c.insertions[k], ins_total ? double(c.insertions[k]) / ins_total : 0.0, true);
  return svg + "</svg>\n";
}

}  // namespace ghtk::grasp
