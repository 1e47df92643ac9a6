// Writing adaptation macros as HTK's HModel does (PutAdaptXForm,
// PutBaseClass, PutRegTree; SaveOneXForm's file), text or binary.
#pragma once
#include <string>

#include "hmmdefs/adapt/adapt_xform.h"

namespace ghtk {

// The bytes of a transform file as SaveOneXForm writes it: `~a "name"`,
// then the transform; base classes and parents that are macros are
// referred to by name.
std::string format_adapt_xform(const AdaptXForm& x, bool binary, bool natural_order = false);
// A ~b macro with its classes (PutBaseClass in a macro).
std::string format_base_class(const BaseClass& bc, bool binary, int num_streams,
                              bool natural_order = false);
// A ~r macro (PutRegTree): its base classes by name, nodes depth first.
std::string format_reg_tree(const RegTree& t, bool binary, int num_streams,
                            bool natural_order = false);

}  // namespace ghtk
