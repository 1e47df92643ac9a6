#include "hmmdefs/adapt/adapt_library.h"

#include <unordered_set>

#include "hmmdefs/mmf/mmf_parser.h"
#include "hmmdefs/model/itemlist.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {

std::string read_name(MmfSource& src, const std::string& what) {
  std::string s;
  if (!src.read_string(s)) raise(7013, what);
  return s;
}

int read_count(MmfSource& src, const Token& tok, const char* what) {
  int v = 0;
  if (!src.read_int(v, tok.binary)) src.error(what);
  return v;
}

// HTK's CompressItemList: the class keeps each Gaussian once, the first
// time the list names it, and (prepending) in reverse order.
std::vector<ClassComponent> class_components(const ItemList& l) {
  std::vector<ClassComponent> out;
  std::unordered_set<const MixPdf*> seen;
  for (const Item& it : l.items) {
    MixPdf* pdf = it.mix_elem().pdf.get();
    if (seen.insert(pdf).second) out.push_back({it.hmm, it.state, it.stream, it.mix, pdf});
  }
  return {out.rbegin(), out.rend()};
}

const RegTreeNode* find_node(const RegTree& t, int pos, int index, const RegTreeNode* found) {
  const RegTreeNode& n = t.nodes[pos];
  if (n.index == index) found = &n;
  for (int c : n.children) found = find_node(t, c, index, found);
  return found;
}

}  // namespace

void check_base_class(const HmmSet& hs, const BaseClass& bc) {
  std::unordered_set<const MixPdf*> seen;
  for (const auto& cls : bc.classes)
    for (const ClassComponent& c : cls)
      if (!seen.insert(c.pdf).second)
        throw HtkError(999, "Component specified multiple times")
            .wrap(999, "BaseClass check failed");
  if (static_cast<int>(seen.size()) != hs.num_mix_indexed())
    throw HtkError(999, strf("Components missing from Base Class list (%d %d)",
                             static_cast<int>(seen.size()), hs.num_mix_indexed()))
        .wrap(999, "BaseClass check failed");
}

const std::string& AdaptLibrary::file_of(char type, const std::string& name) const {
  static const std::string none;
  auto it = files_.find(std::string(1, type) + name);
  return it == files_.end() ? none : it->second;
}

// <MMFIDMASK> m <PARAMETERS> kind [<STREAMINFO> ...] <NUMCLASSES> n <CLASS> i {items}...
BaseClassPtr AdaptLibrary::parse_base_class(MmfParser& p, MmfSource& src) {
  if (p.token().sym != Sym::MmfIdMask) src.error("<MMFIDMASK> symbol expected in GetBaseClass");
  auto bc = std::make_shared<BaseClass>();
  bc->mmf_id_mask = read_name(src, "GetBaseClass: cannot read MMFIDMASK");
  p.advance();
  std::string kind = bc->mmf_id_mask;
  if (p.token().sym == Sym::Parameters && !src.read_string(kind))
    src.error("<PARAMETERS> symbol expected in GetBaseClass");
  if (kind != "MIXBASE" && kind != "MEANBASE" && kind != "COVBASE")
    raise(999, "Unknown BaseClass kind");
  bc->kind = kind;
  p.advance();
  if (p.token().sym == Sym::StreamInfo) {
    const int n = read_count(src, p.token(), "Num Streams Expected");
    if (n >= 10) src.error("Stream limit exceeded");
    if (n < 1) src.error("Num Streams Expected");
    bc->swidth.resize(n);
    for (int& w : bc->swidth) w = read_count(src, p.token(), "Stream Widths Expected");
    for (int i = 0; i < n; ++i)
      if (i >= hs_.opts.num_streams() || bc->swidth[i] != hs_.opts.swidth[i])
        raise(999, strf("Stream width %d [%d] does not match model set [%d]", i + 1, bc->swidth[i],
                        i < hs_.opts.num_streams() ? hs_.opts.swidth[i] : 0));
    p.advance();
  } else if (hs_.opts.num_streams() != 1) {
    raise(999, "<STREAMINFO> must be specified in multiple stream base classes");
  }
  if (p.token().sym != Sym::NumClasses) src.error("<NUMCLASSES> symbol expected in GetBaseClass");
  const int n =
      read_count(src, p.token(), "Number of baseclasses for regression base class expected");
  // Each class takes at least a keyword: a larger count is a corrupt file.
  if (n < 0 || !src.can_hold(static_cast<size_t>(n), p.token().binary))
    src.error("Number of baseclasses for regression base class expected");
  bc->classes.resize(n);
  p.advance();
  get_base_classes(p, src, *bc);
  check_base_class(hs_, *bc);
  return bc;
}

void AdaptLibrary::get_base_classes(MmfParser& p, MmfSource& src, BaseClass& bc) {
  for (int i = 1; i <= bc.num_classes(); ++i) {
    if (p.token().sym != Sym::Class) src.error("<CLASS> symbol expected in GetBaseClass");
    if (read_count(src, p.token(), "Number of class expected") != i)
      raise(999, "Error reading classes in BaseClass");
    size_t pos = src.offset();
    const ItemList l = parse_item_list(src.text(), pos, hs_, 'm', true);
    src.seek(pos);
    bc.classes[i - 1] = class_components(l);
    p.advance();
  }
}

// After <BASECLASS>: a ~b "name" reference (HTK's LoadBaseClass) or the
// classes themselves.
BaseClassPtr AdaptLibrary::base_class_at(MmfParser& p, MmfSource& src, const char* fn) {
  if (!(p.token().sym == Sym::Macro && p.token().macro_type == 'b'))
    return parse_base_class(p, src);
  BaseClassPtr b =
      base_class(read_name(src, (std::string(fn) + ": cannot read base class macro name").c_str()));
  p.advance();
  return b;
}

// <BASECLASS> (~b "name" | a base class) then <NODE>/<TNODE> lines.
RegTreePtr AdaptLibrary::parse_reg_tree(MmfParser& p, MmfSource& src) {
  if (p.token().sym != Sym::BaseClass) src.error("Regression Tree definition expected");
  auto t = std::make_shared<RegTree>();
  p.advance();
  t->bclass = base_class_at(p, src, "GetRegTree");
  t->nodes.push_back(RegTreeNode{1, {}, {}});
  get_reg_nodes(p, src, *t);
  return t;
}

void AdaptLibrary::get_reg_nodes(MmfParser& p, MmfSource& src, RegTree& t) {
  while (p.token().sym == Sym::Node || p.token().sym == Sym::TNode) {
    const Token tok = p.token();
    const int index = read_count(src, tok, "Node index for regression tree expected");
    const RegTreeNode* found = find_node(t, 0, index, nullptr);
    if (!found) raise(999, "Nodes are expected in numerical order");
    const size_t pos = static_cast<size_t>(found - t.nodes.data());
    if (tok.sym == Sym::Node) {
      const int n = read_count(src, tok, "Number of children for regression tree expected");
      for (int c = 0; c < n; ++c) {
        const int child = read_count(src, tok, "Node index of child in regression tree expected");
        t.nodes[pos].children.push_back(static_cast<int>(t.nodes.size()));
        t.nodes.push_back(RegTreeNode{child, {}, {}});
      }
    } else {
      const int n =
          read_count(src, tok, "Number of baseclasses for regression base class expected");
      for (int c = 0; c < n; ++c)
        t.nodes[pos].base_classes.push_back(
            read_count(src, tok, "Baseclass number for regression base class expected"));
    }
    p.advance();
  }
}

// <ADAPTKIND> k <BASECLASS> ... [<PARENTXFORM> ...] <XFORMSET> ... <XFORMWGTSET> ...
// HTK reads no token after the last <CLASSXFORM>.
AdaptXFormPtr AdaptLibrary::parse_adapt_xform(MmfParser& p, MmfSource& src) {
  if (p.token().sym != Sym::AdaptKind) src.error("<ADAPTKIND> symbol expected in GetAdaptXForm");
  auto x = std::make_shared<AdaptXForm>();
  x->akind = adapt_kind_from(read_name(src, "GetAdaptXForm: cannot read Transform Kind"));
  p.advance();
  if (p.token().sym != Sym::BaseClass) src.error("<BASECLASS> symbol expected");
  p.advance();
  x->bclass = base_class_at(p, src, "GetAdaptXForm");
  if (p.token().sym == Sym::ParentXForm) {
    p.advance();
    if (p.token().sym == Sym::Macro && p.token().macro_type == 'a') {
      x->parent = xform(read_name(src, "GetAdaptXForm: cannot read parent macro name"));
      p.advance();
    } else {
      x->parent = parse_adapt_xform(p, src);
    }
  }
  if (p.token().sym != Sym::XFormSet) src.error("<XFORMSET> symbol expected");
  p.advance();
  get_xform_set(p, src, *x);
  get_weights(p, src, *x);
  return x;
}

void AdaptLibrary::get_xform_set(MmfParser& p, MmfSource& src, AdaptXForm& x) {
  if (p.token().sym == Sym::Macro && p.token().macro_type == 'g')
    raise(7037, "GetXFormSet: ~g transform-set macros are not supported in " + src.name());
  if (p.token().sym != Sym::XFormKind) src.error("<XFORMKIND> symbol expected in GetXFormSet");
  x.xkind = xform_kind_from(read_name(src, "GetXFormSet: cannot read Transform Kind"));
  p.advance();
  if (p.token().sym != Sym::NumXForms) src.error("<NUMXFORMS> symbol expected");
  const int n = read_count(src, p.token(), "Baseclasse number for regression base class expected");
  p.advance();
  for (int i = 1; i <= n; ++i) {
    if (p.token().sym != Sym::LinXForm) src.error("<LINXFORM> symbol expected");
    if (read_count(src, p.token(), "Transform number expected") != i)
      src.error("Inconsistency in transform definition");
    p.advance();
    if (p.token().sym == Sym::Macro)
      raise(7037, "GetLinXForm: ~f transform macros are not supported in " + src.name());
    x.xforms.push_back(p.lin_xform());
  }
}

void AdaptLibrary::get_weights(MmfParser& p, MmfSource& src, AdaptXForm& x) {
  if (p.token().sym != Sym::XFormWgtSet) src.error("<XFORMWGTSET> symbol expected");
  x.assign.assign(x.bclass->num_classes(), 0);
  for (int i = 1; i <= x.bclass->num_classes(); ++i) {
    p.advance();
    if (p.token().sym != Sym::ClassXForm) src.error("<CLASSXFORM> symbol expected");
    if (read_count(src, p.token(), "Weight class expected") != i)
      src.error("Inconsistency in transform weight definition");
    x.assign[i - 1] = read_count(src, p.token(), "XForm class expected");
    if (x.assign[i - 1] < 0 || x.assign[i - 1] > static_cast<int>(x.xforms.size()))
      src.error("XForm class out of range");
  }
}

// HTK's GetXFormMacros: ~a, ~b and ~r definitions while the token is a macro.
void AdaptLibrary::read_macros(MmfParser& p, MmfSource& src) {
  while (p.token().sym == Sym::Macro) {
    const char type = p.token().macro_type;
    std::string name;
    if (!src.read_string(name))
      raise(999, "GetXFormMacros: Macro name expected in macro file " + src.name());
    p.advance();
    files_[std::string(1, type) + name] = src.name();
    if (type == 'a') {
      AdaptXFormPtr x = parse_adapt_xform(p, src);
      x->macro = name;
      xforms_[name] = x;
    } else if (type == 'b') {
      BaseClassPtr b = parse_base_class(p, src);
      b->macro = name;
      bclasses_[name] = b;
    } else if (type == 'r') {
      RegTreePtr t = parse_reg_tree(p, src);
      t->macro = name;
      trees_[name] = t;
    } else {
      throw HtkError(7037, "GetXFormMacros: bad macro type in xform file " + src.name())
          .wrap(999, "Error in XForm macro file " + src.name());
    }
  }
}

template <class T>
std::shared_ptr<T> AdaptLibrary::load(char type, const std::string& name,
                                      std::map<std::string, std::shared_ptr<T>>& known) {
  if (auto it = known.find(name); it != known.end()) return it->second;
  // A transform whose parent (or a class set whose file) leads back to
  // itself would be read for ever.
  const std::string key = std::string(1, type) + name;
  if (!loading_.insert(key).second)
    raise(999, strf("LoadOneXForm: macro ~%c %s refers to itself", type, name.c_str()));
  struct Done {
    std::set<std::string>& s;
    std::string k;
    ~Done() { s.erase(k); }
  } done{loading_, key};
  std::optional<MacroFile> file = finder_(name);
  if (!file) raise(7035, "Failed to find macroname " + name);
  MmfSource src(file->path, std::move(file->data), false);
  MmfParser p(hs_, src, nullptr);
  p.advance();
  read_macros(p, src);
  if (auto it = known.find(name); it != known.end()) return it->second;
  std::shared_ptr<T> s;  // a file without macro headers: the structure itself
  if constexpr (std::is_same_v<T, BaseClass>)
    s = parse_base_class(p, src);
  else if constexpr (std::is_same_v<T, RegTree>)
    s = parse_reg_tree(p, src);
  else
    s = parse_adapt_xform(p, src);
  s->macro = name;
  files_[std::string(1, type) + name] = src.name();
  return known[name] = s;
}

BaseClassPtr AdaptLibrary::base_class(const std::string& name) {
  return load('b', name, bclasses_);
}
RegTreePtr AdaptLibrary::reg_tree(const std::string& name) { return load('r', name, trees_); }
AdaptXFormPtr AdaptLibrary::xform(const std::string& name) { return load('a', name, xforms_); }

}  // namespace ghtk
