#include "bindings.h"

#include <pybind11/eval.h>

namespace gsp::python {

namespace {

// pybind11's TypeError for arguments that match no binding lists every
// signature and repeats the arguments; a Python user expects Python's one
// line. Each function and constructor of the module is wrapped to say it so:
// "Stage(robot, max_condition: float = 1000.0): got ('M600', max_condition='a')".
constexpr const char* kWrap = R"py(
import functools as _functools
import re as _re

def _short_type_errors(module):
    marks = ("incompatible function arguments", "incompatible constructor arguments")

    def shorten(name, function, method=False):
        @_functools.wraps(function)
        def call(*args, **kwargs):
            try:
                return function(*args, **kwargs)
            except TypeError as e:
                text = str(e)
                if not any(mark in text for mark in marks):
                    raise
                lines = [l.strip() for l in text.splitlines()]
                signature = next((l[3:] for l in lines if l.startswith("1. ")), "")
                signature = signature.split(" -> ")[0].replace(": handle", "")
                if signature.startswith("gsp."):
                    signature = signature[len("gsp."):]
                signature = _re.sub(r"^\(self(: [^,)]*)?(, )?", "(", signature)
                shown = args[1:] if method else args
                given = ", ".join([repr(a) for a in shown] + [f"{k}={v!r}" for k, v in kwargs.items()])
                head = signature if signature.startswith(name) else name + signature
                raise TypeError(f"{head}: the arguments do not match, got ({given})") from None
        return call

    for name in dir(module):
        value = getattr(module, name)
        if type(value).__name__ == "builtin_function_or_method":
            setattr(module, name, shorten(name, value))
        elif isinstance(value, type) and value.__module__ == "gsp":
            for attribute, member in list(value.__dict__.items()):
                if type(member).__name__ != "instancemethod":
                    continue
                if attribute == "__init__":
                    value.__init__ = shorten(name, member, method=True)
                elif not attribute.startswith("__"):
                    setattr(value, attribute, shorten(name + "." + attribute, member, method=True))
)py";

}  // namespace

void shortenTypeErrors(py::module_& m) {
  py::dict scope;
  py::exec(kWrap, scope);
  scope["_short_type_errors"](m);
}

}  // namespace gsp::python
