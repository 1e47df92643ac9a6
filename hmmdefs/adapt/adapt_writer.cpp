#include "hmmdefs/adapt/adapt_writer.h"

#include "hmmdefs/mmf/mmf_emitter.h"
#include "htkio/base/error.h"

namespace ghtk {

namespace {

class AdaptEmitter : public MmfEmitter {
 public:
  AdaptEmitter(bool binary, bool natural, int num_streams)
      : MmfEmitter(binary, natural), num_streams_(num_streams) {}

  // A macro is written by name; an inline one in full (HTK's nUse test).
  void base_class(const BaseClass& bc, bool in_macro) {
    if (!bc.macro.empty() || in_macro) macro_header('b', bc.macro);
    if (!bc.macro.empty() && !in_macro) return;
    sym(Sym::MmfIdMask);
    out += " " + bc.mmf_id_mask + " ";
    nl();
    sym(Sym::Parameters);
    out += rewrite_string(bc.kind, '"');
    nl();
    sym(Sym::NumClasses);
    num(bc.num_classes());
    nl();
    for (int c = 1; c <= bc.num_classes(); ++c) {
      sym(Sym::Class);
      num(c);
      out += " {";
      const auto& cls = bc.classes[c - 1];
      for (size_t i = 0; i < cls.size(); ++i) {
        const ClassComponent& k = cls[i];
        if (i > 0) out += ",";
        if (num_streams_ == 1)
          out += strf("%s.state[%d].mix[%d]", k.hmm->name.c_str(), k.state, k.mix);
        else
          out += strf("%s.state[%d].stream[%d].mix[%d]", k.hmm->name.c_str(), k.state, k.stream,
                      k.mix);
      }
      out += "}\n";
    }
  }

  void reg_node(const RegTree& t, const RegTreeNode& n) {
    if (n.children.empty()) {
      sym(Sym::TNode);
      num(n.index);
      num(static_cast<int>(n.base_classes.size()));
      for (int b : n.base_classes) num(b);
      nl();
      return;
    }
    sym(Sym::Node);
    num(n.index);
    num(static_cast<int>(n.children.size()));
    for (int c : n.children) num(t.nodes[c].index);
    nl();
    for (int c : n.children) reg_node(t, t.nodes[c]);
  }

  void adapt_xform(const AdaptXForm& x, bool in_macro) {
    if (!x.macro.empty() || in_macro) macro_header('a', x.macro);
    if (!x.macro.empty() && !in_macro) return;
    sym(Sym::AdaptKind);
    out += std::string(adapt_kind_name(x.akind)) + "\n";
    sym(Sym::BaseClass);
    base_class(*x.bclass, false);
    if (x.parent) {
      sym(Sym::ParentXForm);
      adapt_xform(*x.parent, false);
    }
    sym(Sym::XFormSet);
    nl();
    sym(Sym::XFormKind);
    out += std::string(xform_kind_name(x.xkind)) + "\n";
    sym(Sym::NumXForms);
    num(static_cast<int>(x.xforms.size()));
    nl();
    for (size_t i = 0; i < x.xforms.size(); ++i) {
      sym(Sym::LinXForm);
      num(static_cast<int>(i + 1));
      nl();
      lin_xform(x.xforms[i]);
    }
    sym(Sym::XFormWgtSet);
    nl();
    for (size_t b = 0; b < x.assign.size(); ++b) {
      sym(Sym::ClassXForm);
      num(static_cast<int>(b + 1));
      num(x.assign[b]);
      out += "\n";  // HTK ends these lines in binary files too
    }
  }

 private:
  int num_streams_;
};

}  // namespace

std::string format_adapt_xform(const AdaptXForm& x, bool binary, bool natural_order) {
  AdaptEmitter e(binary, natural_order, 1);
  e.out = "~a " + rewrite_string(x.macro, '"');
  e.nl();
  AdaptXForm body = x;
  body.macro.clear();  // SaveOneXForm writes the header itself, then the body
  e.adapt_xform(body, false);
  return e.out;
}

std::string format_base_class(const BaseClass& bc, bool binary, int num_streams,
                              bool natural_order) {
  AdaptEmitter e(binary, natural_order, num_streams);
  e.base_class(bc, true);
  return e.out;
}

std::string format_reg_tree(const RegTree& t, bool binary, int num_streams, bool natural_order) {
  AdaptEmitter e(binary, natural_order, num_streams);
  e.macro_header('r', t.macro);
  e.sym(Sym::BaseClass);
  e.base_class(*t.bclass, false);
  e.reg_node(t, t.nodes[0]);
  return e.out;
}

}  // namespace ghtk
