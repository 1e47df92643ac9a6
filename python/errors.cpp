// grasphtk.HtkError: an HtkError as a Python exception. .code is HTK's
// number (of the outermost frame, the one HTK exits with), .message the
// frames' texts as HTK prints them (innermost first, one per line) and
// .frames the (code, text) pairs.
#include <pybind11/eval.h>

#include <string>

#include "htkio/base/error.h"
#include "python/bindings.h"

namespace ghtk::py {

namespace {

// Defined in Python so that it is an ordinary Exception subclass with
// attributes, picklable and printable as any other.
constexpr const char* kErrorClass = R"(
class HtkError(Exception):
    """An HTK error: .code (HTK's error number), .message, .frames."""

    def __init__(self, code, message, frames=()):
        super().__init__(code, message)
        self.code = code
        self.message = message
        self.frames = list(frames)

    def __str__(self):
        return "[%d] %s" % (self.code, self.message)
)";

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const HtkError& e) {
    // Looked up at translation time rather than kept in a static.
    pb::object cls = pb::module_::import("grasphtk").attr("HtkError");
    pb::list frames;
    std::string message;
    for (const ErrorFrame& f : e.frames()) {
      frames.append(pb::make_tuple(f.code, f.text));
      message += (message.empty() ? "" : "\n") + f.text;
    }
    pb::object err = cls(e.code(), message, frames);
    PyErr_SetObject(cls.ptr(), err.ptr());
  }
}

}  // namespace

void bind_errors(pb::module_& m) {
  pb::exec(kErrorClass, m.attr("__dict__"));
  pb::register_exception_translator(&translate);
}

}  // namespace ghtk::py
