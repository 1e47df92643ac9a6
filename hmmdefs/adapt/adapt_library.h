// The adaptation macros a tool has met (HTK keeps them in the model set's
// macro table with fidx LOADFIDX): base classes, regression trees and
// transforms, found by name as HModel's LoadBaseClass, LoadRegTree and
// LoadOneXForm find them. A name not yet known is asked of the finder (the
// driver looks for a file of that name in the -J directories); every macro
// of that file is read (HTK's GetXFormMacros), and a file without macro
// headers is read as the one structure asked for.
#pragma once
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "hmmdefs/adapt/adapt_xform.h"

namespace ghtk {

class MmfParser;
class MmfSource;

// A macro file: its name (for messages) and its bytes.
struct MacroFile {
  std::string path;
  std::string data;
};

class AdaptLibrary {
 public:
  // The finder returns the file holding macro `name`, or nothing (then
  // HtkError 7035 "Failed to find macroname NAME").
  using Finder = std::function<std::optional<MacroFile>(const std::string& name)>;
  AdaptLibrary(HmmSet& hs, Finder finder) : hs_(hs), finder_(std::move(finder)) {}

  BaseClassPtr base_class(const std::string& name);
  RegTreePtr reg_tree(const std::string& name);
  AdaptXFormPtr xform(const std::string& name);
  // The file macro ~type "name" came from (HTK's fname), for trace lines.
  const std::string& file_of(char type, const std::string& name) const;

  // Parsers of the structures (public for the readers of each kind).
  BaseClassPtr parse_base_class(MmfParser& p, MmfSource& src);
  RegTreePtr parse_reg_tree(MmfParser& p, MmfSource& src);
  AdaptXFormPtr parse_adapt_xform(MmfParser& p, MmfSource& src);

 private:
  template <class T>
  std::shared_ptr<T> load(char type, const std::string& name,
                          std::map<std::string, std::shared_ptr<T>>& known);
  void read_macros(MmfParser& p, MmfSource& src);
  BaseClassPtr base_class_at(MmfParser& p, MmfSource& src, const char* fn);
  void get_base_classes(MmfParser& p, MmfSource& src, BaseClass& bc);
  void get_reg_nodes(MmfParser& p, MmfSource& src, RegTree& t);
  void get_xform_set(MmfParser& p, MmfSource& src, AdaptXForm& x);
  void get_weights(MmfParser& p, MmfSource& src, AdaptXForm& x);

  HmmSet& hs_;
  Finder finder_;
  std::map<std::string, BaseClassPtr> bclasses_;
  std::map<std::string, RegTreePtr> trees_;
  std::map<std::string, AdaptXFormPtr> xforms_;
  std::map<std::string, std::string> files_;
  std::set<std::string> loading_;  // macros being read (type + name)
};

// HTK's CheckBaseClass: every Gaussian of the set in exactly one class
// (HtkError 999 "BaseClass check failed" after "Component specified
// multiple times" or "Components missing from Base Class list (n m)").
void check_base_class(const HmmSet& hs, const BaseClass& bc);

}  // namespace ghtk
