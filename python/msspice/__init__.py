"""msspice: the AC simulator of electro-mechano-acoustic circuits, from Python.

A deck (a netlist, see msspice-netlist(5)) is read once and run any number
of times, each run with its own values of the deck's top-level .param
names, as ``msspice run -D NAME=VALUE`` does. A run returns every variant
the deck asks for (its .step or .doe values, or an .optimize search's start
and optimum) with, for each, the sweep's frequencies, the printed columns
and the .meas values, as numpy arrays and floats: the same doubles
``msspice run --digits 17`` prints.

    import msspice
    deck = msspice.Deck("closed-box-step.cir")
    res = deck.run(vb=2e-6)                 # overrides: .param name=value, SI
    f = res.freq()                          # variant 0's frequencies (Hz)
    spl = res["spl(front)"]                 # a column of variant 0, by its CSV name
    for k in range(res.variants):
        print(res.params(k), res.measures(k)["fc"])

Errors (a deck that does not read, a bad override, out of memory) raise
msspice.Error, whose .diagnostics holds the messages ``msspice run`` prints
on standard error and .status the library's status code. A Deck may be run
from several threads at once (each run releases the GIL for its duration).

The module loads the shared library it was installed with (libmsspice.so.0
of the same prefix); $MSSPICE_LIBRARY names another.
"""
import ctypes as _c
import operator as _operator
import os as _os

import numpy as _np

__all__ = ["Deck", "Result", "Error", "STATUS", "version"]

#: The library's status codes (msspice(3)), by name.
STATUS = {
    "ok": 0, "input": 1, "solve": 2, "nomem": 3, "io": 4, "internal": 5, "argument": 6,
}


def _library_path():
    path = _os.environ.get("MSSPICE_LIBRARY")
    if path:
        return path
    try:
        from . import _installed
        return _installed.LIBRARY
    except ImportError:
        return "libmsspice.so.0"


_lib = _c.CDLL(_library_path())
_P, _I, _D, _S = _c.c_void_p, _c.c_int, _c.c_double, _c.c_char_p
_IP, _DP = _c.POINTER(_c.c_int), _c.POINTER(_c.c_double)
for _name, _res, _args in [
    ("msspice_deck_open", _P, [_S, _IP]),
    ("msspice_deck_parse", _P, [_S, _S, _IP]),
    ("msspice_deck_status", _I, [_P]),
    ("msspice_deck_diagnostics", _S, [_P]),
    ("msspice_deck_free", None, [_P]),
    ("msspice_run", _P, [_P, _I, _c.POINTER(_S), _DP, _IP]),
    ("msspice_result_status", _I, [_P]),
    ("msspice_result_diagnostics", _S, [_P]),
    ("msspice_result_variants", _I, [_P]),
    ("msspice_result_points", _I, [_P, _I]),
    ("msspice_result_columns", _I, [_P]),
    ("msspice_result_column_name", _S, [_P, _I]),
    ("msspice_result_freq", _DP, [_P, _I]),
    ("msspice_result_column", _DP, [_P, _I, _I]),
    ("msspice_result_measures", _I, [_P]),
    ("msspice_result_measure_name", _S, [_P, _I]),
    ("msspice_result_measure", _D, [_P, _I, _I]),
    ("msspice_result_params", _I, [_P]),
    ("msspice_result_param_name", _S, [_P, _I]),
    ("msspice_result_param", _D, [_P, _I, _I]),
    ("msspice_result_free", None, [_P]),
    ("msspice_status_string", _S, [_I]),
    ("msspice_version", _S, []),
]:
    _f = getattr(_lib, _name)
    _f.restype, _f.argtypes = _res, _args


def _text(b):
    return b.decode("utf-8", "replace") if b else ""


def version():
    """The version of the loaded library, e.g. "0.2.0"."""
    return _text(_lib.msspice_version())


class Error(Exception):
    """A deck that cannot be read or run.

    .status is the library's status code (a value of msspice.STATUS),
    .diagnostics the messages in msspice's "file:line:col: error: ..." form
    (str, possibly several lines); str(error) gives both.
    """

    def __init__(self, status, diagnostics):
        self.status = status
        self.diagnostics = diagnostics
        what = _text(_lib.msspice_status_string(status))
        super().__init__(what + (":\n" + diagnostics.rstrip("\n") if diagnostics else ""))


class Deck:
    """A netlist, parsed and checked once.

    Deck(path) reads the file (its .include and data files relative to it);
    Deck.from_text(text, name="deck.cir") reads a string as if it were the
    file name. Either raises msspice.Error if the deck is in error.
    .diagnostics holds the warnings and notes of reading it ("" if none).
    """

    def __init__(self, path, _text_=None, _name=None):
        st = _c.c_int(0)
        if _text_ is None:
            h = _lib.msspice_deck_open(_os.fsencode(path), _c.byref(st))
        else:
            h = _lib.msspice_deck_parse(_text_.encode("utf-8"), _os.fsencode(_name), _c.byref(st))
        if not h:
            raise Error(st.value, "")
        self._h = h
        self.name = _name if _text_ is not None else str(path)
        self.diagnostics = _text(_lib.msspice_deck_diagnostics(h))
        if st.value != 0:
            self.close()
            raise Error(st.value, self.diagnostics)

    @classmethod
    def from_text(cls, text, name="<text>"):
        """The deck in the string text; name is the file name its messages give."""
        return cls(None, _text_=text, _name=name)

    def run(self, **overrides):
        """Runs the deck; keyword arguments override top-level .param values.

        deck.run(vb=2e-6, rv=0.01) is ``msspice run -D vb=2e-6 -D rv=0.01``
        (values in SI units, as floats; names in any case). Returns a
        Result. Raises msspice.Error for a bad override or value, or out of
        memory; a run with points the solver could not solve (singular)
        returns its Result, whose .status is STATUS["solve"] and whose
        values there are NaN.
        """
        n = len(overrides)
        names = (_S * (n + 1))(*[k.encode("utf-8") for k in overrides])
        values = (_D * (n + 1))(*[float(v) for v in overrides.values()])
        st = _c.c_int(0)
        h = _lib.msspice_run(self._h, n, names, values, _c.byref(st))
        if not h:
            raise Error(st.value, "")
        res = Result(h)
        if st.value not in (0, STATUS["solve"]):
            diag = res.diagnostics
            del res
            raise Error(st.value, diag)
        return res

    def close(self):
        """Releases the deck (also done when it is garbage-collected)."""
        if getattr(self, "_h", None):
            _lib.msspice_deck_free(self._h)
            self._h = None

    def __del__(self):
        self.close()

    def __repr__(self):
        return "msspice.Deck(%r)" % self.name


class Result:
    """Every variant of one run.

    .variants   the number of variants (1 unless the deck steps something)
    .columns    the printed quantities' names, as in the CSV header
                (e.g. ["vdb(out)", "vp(out)"]; freq and the stepped
                parameters are not columns)
    .param_names, .measure_names   the stepped parameters' and the .meas names
    .status, .diagnostics          the run's status code and messages
    result[name]                   column name of variant 0 (numpy array)
    result.column(name, variant=k) column name of variant k
    result.freq(variant=0)         the frequencies (Hz) of a variant
    result.measures(variant=0)     {measure name: value}, NaN where one failed
    result.params(variant)         {stepped parameter: its value in the variant}
    The arrays are copies: they outlive the result.
    """

    def __init__(self, h):
        self._h = h
        L = _lib
        self.status = L.msspice_result_status(h)
        self.diagnostics = _text(L.msspice_result_diagnostics(h))
        self.variants = L.msspice_result_variants(h)
        self.columns = [_text(L.msspice_result_column_name(h, j)) for j in range(L.msspice_result_columns(h))]
        self.measure_names = [_text(L.msspice_result_measure_name(h, j)) for j in range(L.msspice_result_measures(h))]
        self.param_names = [_text(L.msspice_result_param_name(h, j)) for j in range(L.msspice_result_params(h))]

    def _variant(self, variant):
        try:
            variant = _operator.index(variant)   # an int, or a numpy integer
        except TypeError:
            raise TypeError("variant must be an integer, got %r" % (variant,)) from None
        if not 0 <= variant < self.variants:
            raise IndexError("variant %r: the run has variants 0 to %d" % (variant, self.variants - 1))
        return variant

    def _array(self, p, variant):
        n = _lib.msspice_result_points(self._h, variant)
        return _np.ctypeslib.as_array(p, shape=(n,)).copy() if n > 0 else _np.zeros(0)

    def freq(self, variant=0):
        """The frequencies (Hz) of variant `variant`, a numpy array."""
        v = self._variant(variant)
        return self._array(_lib.msspice_result_freq(self._h, v), v)

    def column(self, name, variant=0):
        """Column `name` (as in .columns, e.g. "spl(front)") of a variant, a numpy array."""
        v = self._variant(variant)
        try:
            j = self.columns.index(name)
        except ValueError:
            raise KeyError("%r: the run's columns are %s" % (name, ", ".join(self.columns))) from None
        return self._array(_lib.msspice_result_column(self._h, v, j), v)

    def __getitem__(self, name):
        return self.column(name, 0)

    def measures(self, variant=0):
        """The .meas values of a variant: {name: float}, NaN where a measure failed."""
        v = self._variant(variant)
        return {m: _lib.msspice_result_measure(self._h, v, j) for j, m in enumerate(self.measure_names)}

    def params(self, variant=0):
        """The stepped parameters of a variant: {name: float} ({} if nothing is stepped)."""
        v = self._variant(variant)
        return {p: _lib.msspice_result_param(self._h, v, j) for j, p in enumerate(self.param_names)}

    def __del__(self):
        if getattr(self, "_h", None):
            _lib.msspice_result_free(self._h)
            self._h = None

    def __repr__(self):
        return "<msspice.Result: %d variant%s, columns %s>" % (
            self.variants, "" if self.variants == 1 else "s", ", ".join(self.columns))
