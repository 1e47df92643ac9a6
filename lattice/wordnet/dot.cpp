#include "lattice/wordnet/dot.h"

#include "htkio/base/strings.h"

namespace ghtk {

namespace {

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void body(std::string& out, const Lattice& lat, const std::string& prefix, const std::string& indent) {
  const int st = lat.start_node(), en = lat.end_node();
  for (size_t i = 0; i < lat.nodes.size(); ++i) {
    const SlfNode& n = lat.nodes[i];
    const bool ends = static_cast<int>(i) == st || static_cast<int>(i) == en;
    out += indent + quote(prefix + std::to_string(i)) + " [";
    if (n.sublat)
      out += "shape=box, label=" + quote("L=" + *n.sublat);
    else if (n.is_null())
      out += std::string("shape=") + (ends ? "doublecircle" : "point") +
             (ends ? ", label=\"\", width=0.15" : "");
    else
      out += std::string("shape=") + (ends ? "doublecircle" : "ellipse") + ", label=" + quote(n.word);
    out += "];\n";
  }
  for (const SlfLink& l : lat.links) {
    out += indent + quote(prefix + std::to_string(l.start)) + " -> " +
           quote(prefix + std::to_string(l.end));
    if (l.lm != 0.0) out += " [label=" + quote(strf("%.2f", l.lm)) + "]";
    out += ";\n";
  }
}

}  // namespace

std::string format_dot(const Lattice& lat, const std::string& name) {
  std::string out = "digraph " + quote(name) + " {\n  rankdir=LR;\n";
  for (size_t k = 0; k < lat.sublattices.size(); ++k) {
    const Lattice& s = lat.sublattices[k];
    out += "  subgraph " + quote("cluster_" + s.sublat_name) + " {\n    label=" +
           quote("SUBLAT " + s.sublat_name) + ";\n";
    body(out, s, s.sublat_name + ":", "    ");
    out += "  }\n";
  }
  body(out, lat, "", "  ");
  return out + "}\n";
}

}  // namespace ghtk
