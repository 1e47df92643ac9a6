// The input-transform part of the HMM definition language (HModel's
// GetInputXForm, GetLinXForm, GetBias, GetTransform) and the reading of a
// transform file as HHEd's XF does (LoadInputXForm). Sub-macros of a
// transform (~f, ~x, ~y) are not supported.
#include "hmmdefs/mmf/mmf_parser.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

namespace {
// HTK reads block counts and sizes as ints; ours must also fit in memory.
constexpr int kMaxBlocks = 32767;
}  // namespace

std::vector<float> MmfParser::get_floats(int n, const char* what) {
  if (n < 0 || !src_.can_hold(static_cast<size_t>(n), tok_.binary)) src_.error(what);
  std::vector<float> v(n);
  if (!src_.read_floats(v.data(), n, tok_.binary)) src_.error(what);
  return v;
}

std::vector<float> MmfParser::get_bias() {
  if (tok_.sym != Sym::Bias) src_.error("<BIAS> symbol expected in GetBias");
  short n = 0;
  if (!src_.read_short(n, tok_.binary)) src_.error("Size of Bias Vector expected");
  std::vector<float> v = get_floats(n, "Bias Vector expected");
  next();
  return v;
}

XFormBlock MmfParser::get_transform() {
  if (tok_.sym != Sym::XForm) src_.error("<Xform> symbol expected in GetTransform");
  short rows = 0, cols = 0;
  if (!src_.read_short(rows, tok_.binary)) src_.error("Num Rows in Xform matrix expected");
  if (!src_.read_short(cols, tok_.binary)) src_.error("Num Cols in Xform matrix expected");
  XFormBlock b;
  b.rows = rows;
  b.cols = cols;
  b.m = get_floats(rows < 0 || cols < 0 ? -1 : rows * cols, "Transform Matrix expected");
  next();
  return b;
}

void MmfParser::get_block_info(LinXForm& xf) {
  if (tok_.sym != Sym::BlockInfo) src_.error("<BLOCKINFO> symbol expected");
  int n = 0;
  if (!src_.read_int(n, tok_.binary) || n < 1 || n > kMaxBlocks) src_.error("Number of transform blocks expected");
  xf.block_size.resize(n);
  for (int& b : xf.block_size)
    if (!src_.read_int(b, tok_.binary)) src_.error("Size of blocks expected");
  next();
  for (int i = 1; i <= n; ++i) {
    if (tok_.sym != Sym::Block) src_.error("<BLOCK> symbol expected");
    int b = 0;
    if (!src_.read_int(b, tok_.binary)) src_.error("Weight class expected");
    if (b != i) src_.error("Inconsistency in transform definition");
    next();
    xf.blocks.push_back(get_transform());
  }
}

LinXForm MmfParser::get_lin_xform() {
  if (tok_.sym != Sym::VecSize) src_.error("<VECSIZE> symbol expected in GetXFormSet");
  LinXForm xf;
  if (!src_.read_int(xf.vec_size, tok_.binary)) raise(7013, "GetLinXForm: cannot read vector size");
  next();
  if (tok_.sym == Sym::Offset) {
    next();
    xf.bias = get_bias();
  }
  if (tok_.sym == Sym::LogDet) {
    if (!src_.read_float(xf.log_det, tok_.binary)) src_.error("Determinant of transform expected");
    next();
  }
  get_block_info(xf);
  if (tok_.sym == Sym::Variance) xf.var_floor = get_vector(Sym::Variance, 'v', "Variance Vector")->v;
  return xf;
}

InputXFormPtr MmfParser::get_input_xform() {
  if (is_macro('j')) {
    std::string name;
    if (!src_.read_string(name)) raise(7013, "GetStructure: cannot read macro name at " + src_.position());
    InputXFormPtr x = hs_.find_input_xform(name);
    if (!x) raise(7035, strf("GetStructure: no macro %s, type j exists (at ", name.c_str()) + src_.position() + ")");
    ++x->nuse;
    next();
    return x;
  }
  if (tok_.sym != Sym::MmfIdMask) src_.error("<MMFIDMASK> symbol expected in GetInputXForm");
  auto x = std::make_shared<InputXForm>();
  if (!src_.read_string(x->mmf_id_mask)) raise(7013, "GetInputXForm: cannot read MMFIDMASK");
  next();
  if (tok_.sym != Sym::ParmKindSym) src_.error("parameter kind symbol expected");
  x->pkind = tok_.pkind;
  next();
  if (tok_.sym == Sym::PreQual) {
    x->pre_qual = true;
    next();
  }
  if (tok_.sym != Sym::LinXForm) src_.error("<LINXFORM> symbol expected");
  next();
  x->xform = get_lin_xform();
  return x;
}

// <INPUTXFORM> in ~o: a reference to a ~j macro (HTK's LoadInputXForm,
// which does not count the use) or the transform inline.
void MmfParser::get_option_input_xform() {
  next();
  if (!is_macro('j')) {
    hs_.input_xform = get_input_xform();
    hs_.input_xform_file = src_.name();
    return;
  }
  std::string name;
  if (!src_.read_string(name)) raise(7013, "GetOption: cannot read input xform macro name");
  hs_.input_xform = hs_.find_input_xform(name);
  // HTK then looks for a file of that name in its transform directories,
  // which no tool here sets.
  if (!hs_.input_xform) raise_fatal(7035, "Failed to find macroname " + name);
  next();
}

void MmfParser::define_input_xform(const std::string& name, int fidx) {
  if (hs_.find_input_xform(name))
    raise(7036, "NewMacro: macro or model name " + name + " already exists");
  InputXFormPtr x = get_input_xform();
  x->macro = name;
  x->fidx = fidx;
  hs_.input_xform_macros.push_back(x);
}

InputXFormPtr MmfParser::load_xform_file(const std::string& name) {
  next();
  while (tok_.sym == Sym::Macro) {
    char type = tok_.macro_type;
    std::string mname;
    if (!src_.read_string(mname))
      raise(999, "GetXFormMacros: Macro name expected in macro file " + src_.name());
    if (type != 'j')
      raise(7037, strf("GetXFormMacros: macro type ~%c not supported in xform file ", type) + src_.name());
    next();
    define_input_xform(mname, InputXForm::kLoadedFidx);
  }
  if (InputXFormPtr x = hs_.find_input_xform(name)) return x;
  define_input_xform(name, InputXForm::kLoadedFidx);  // a file without the macro header
  return hs_.find_input_xform(name);
}

namespace {
[[noreturn]] void standalone_failure(const std::string& why, const std::string& file) {
  HtkFatalError e(999, "LoadInputXForm: " + why);
  e.wrap(999, "Cannot correctly load input transform from file " + file);
  throw e;
}
}  // namespace

InputXFormPtr MmfParser::load_standalone_xform(const std::string& name) {
  next();
  if (tok_.sym == Sym::Macro) {
    if (tok_.macro_type != 'j')
      standalone_failure("Only Input Transform can be specified with no model set " + src_.name(),
                         src_.name());
    std::string mname;
    if (!src_.read_string(mname))
      standalone_failure("Input XForm macro name expected in macro file " + src_.name(), src_.name());
    if (mname != name)
      standalone_failure("Inconsistent macro names  " + name + " and " + mname + " in file " +
                             src_.name(), src_.name());
    next();
  }
  InputXFormPtr x = get_input_xform();
  x->macro = name;
  return x;
}

}  // namespace ghtk
