#include "htkio/parm/extname.h"

#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

ExtName parse_extname(const std::string& arg) {
  ExtName x;
  std::string name = arg;
  size_t lb = name.find('[');
  if (lb != std::string::npos) {
    size_t comma = name.find(',', lb);
    size_t rb = name.find(']', lb);
    if (comma == std::string::npos)
      raise(5024, "RegisterExtFileName: comma missing in index spec " + arg);
    if (rb == std::string::npos || rb < comma)
      raise(5024, "RegisterExtFileName: ] missing in index spec " + arg);
    auto s = parse_long(name.substr(lb + 1, comma - lb - 1));
    auto e = parse_long(name.substr(comma + 1, rb - comma - 1));
    if (!s || !e || *s < 0)
      raise(5024, "RegisterExtFileName: bad index spec in " + arg);
    x.start = *s;
    x.end = *e;
    name.resize(lb);
  }
  size_t eq = name.find('=');
  if (eq != std::string::npos) {
    x.logical = name.substr(0, eq);
    x.physical = name.substr(eq + 1);
  } else {
    x.logical = x.physical = name;
  }
  if (x.physical.empty()) raise(5024, "RegisterExtFileName: no file name in " + arg);
  return x;
}

}  // namespace ghtk
