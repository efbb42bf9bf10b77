"""The public API is documented in numpydoc form, and every example in the library runs.

Modelled on python-control's ``control/tests/docstrings_test.py``, with the docstrings parsed by
:mod:`numpydoc.docscrape` instead of regular expressions. The public API is what the four faces export in their
``__all__``: ``railride`` (the physics), ``railride.results`` (the data of every figure), ``railride.figures``
(their plots) and ``railride.claims`` (the verdicts); everything else is private and documented in proportion. The
rules for the public API:

* every public function, method, class and property has a non-empty summary;
* a callable has a ``Parameters`` section naming exactly the parameters of its
  signature (``self``/``cls`` left out, ``*args`` written ``*args``), a
  ``Returns`` (or ``Yields``) section unless it returns ``None``, and a
  ``Raises`` section naming every exception its own code raises;
* a dataclass documents exactly its fields in ``Attributes``; any other class
  with constructor arguments documents them in ``Parameters``; a class whose
  constructor (``__init__``/``__post_init__``) raises has ``Raises``;
* everything has an ``Examples`` section, except a :class:`typing.Protocol`
  and its members (an interface has no instance to run them on).

A second test runs every example of every module as a doctest, from empty globals as a reader would: an example
imports what it uses.
"""

import ast
import dataclasses
import doctest
import importlib
import inspect
import pkgutil
import textwrap
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np
import pytest
from numpydoc.docscrape import NumpyDocString

import railride

# Modules not walked: running ``railride.__main__`` would run the command line.
SKIP_MODULES = {"railride.__main__"}


def _modules() -> list:
    """Every module of the package (imported), in name order."""
    names = ["railride"] + [
        m.name for m in pkgutil.walk_packages(railride.__path__, prefix="railride.") if m.name not in SKIP_MODULES
    ]
    return [importlib.import_module(name) for name in sorted(names)]


MODULES = _modules()


@dataclass(frozen=True)
class Entry:
    """One documented object of the public API."""

    name: str  # e.g. "railride.vehicle.Vehicle.replace"
    obj: object
    kind: str  # "function", "method", "class" or "property"
    protocol_member: bool = False


def _is_function(obj: object) -> bool:
    return inspect.isfunction(inspect.unwrap(obj)) if callable(obj) else False


def _is_protocol(cls: type) -> bool:
    return bool(getattr(cls, "_is_protocol", False))


def _members(cls: type, prefix: str) -> Iterator[Entry]:
    protocol = _is_protocol(cls)
    for name, attr in vars(cls).items():
        if name.startswith("_"):
            continue
        if isinstance(attr, property):
            yield Entry(f"{prefix}.{name}", attr, "property", protocol)
        elif isinstance(attr, (staticmethod, classmethod)) or _is_function(attr):
            yield Entry(f"{prefix}.{name}", getattr(cls, name), "method", protocol)


FACES = ("railride", "railride.results", "railride.figures", "railride.claims")
"""The packages whose ``__all__`` is the public API; no other module has an ``__all__``."""


def public_api() -> list[Entry]:
    """Every public function, class, method and property, once each, named by its defining module."""
    seen: dict[int, Entry] = {}
    for face in FACES:
        module = importlib.import_module(face)
        for name in module.__all__:
            obj = getattr(module, name)
            if inspect.ismodule(obj) or id(obj) in seen:
                continue
            if inspect.isclass(obj):
                qual = f"{obj.__module__}.{obj.__qualname__}"
                seen[id(obj)] = Entry(qual, obj, "class")
                for member in _members(obj, qual):
                    seen.setdefault(id(member.obj), member)
            elif _is_function(obj):
                seen[id(obj)] = Entry(f"{obj.__module__}.{obj.__qualname__}", obj, "function")
    return sorted(seen.values(), key=lambda e: e.name)


API = public_api()


def _doc(entry: Entry) -> NumpyDocString:
    return NumpyDocString(inspect.getdoc(entry.obj) or "")


def _names(section: list) -> set[str]:
    """Documented names of a Parameters/Attributes section (``a, b : float`` documents both)."""
    return {part.strip() for p in section for part in p.name.split(",") if part.strip()}


def _source_tree(func: Callable) -> ast.AST:
    return ast.parse(textwrap.dedent(inspect.getsource(inspect.unwrap(func))))


def _raised(func: Callable) -> set[str]:
    """Names of the exceptions raised by ``raise X(...)`` / ``raise X`` in the function's own source."""
    out = set()
    for node in ast.walk(_source_tree(func)):
        if isinstance(node, ast.Raise) and node.exc is not None:
            exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
            name = exc.attr if isinstance(exc, ast.Attribute) else getattr(exc, "id", "")
            if name[:1].isupper():
                out.add(name)
    return out


def _returns_value(func: Callable) -> bool:
    """Whether a call returns something: by the return annotation, else by a ``return <value>`` in the source."""
    inner = inspect.unwrap(func)
    annotation = inspect.signature(inner).return_annotation
    if annotation is not inspect.Signature.empty:
        return annotation not in (None, "None", type(None))
    return any(isinstance(n, ast.Return) and n.value is not None for n in ast.walk(_source_tree(inner)))


def _signature_names(func: Callable) -> set[str]:
    names = set()
    for i, (name, par) in enumerate(inspect.signature(func).parameters.items()):
        if i == 0 and name in ("self", "cls"):
            continue
        stars = {inspect.Parameter.VAR_POSITIONAL: "*", inspect.Parameter.VAR_KEYWORD: "**"}.get(par.kind, "")
        names.add(stars + name)
    return names


def _check_raises(doc: NumpyDocString, raised: set[str], where: str) -> list[str]:
    if not raised:
        return []
    if not doc["Raises"]:
        return [f"no Raises section, but {where} raises {', '.join(sorted(raised))}"]
    documented = {p.type.split(".")[-1].strip() for p in doc["Raises"]} | {p.name for p in doc["Raises"]}
    missing = sorted(raised - documented)
    return [f"Raises section does not name {', '.join(missing)}"] if missing else []


def _check_callable(entry: Entry, doc: NumpyDocString) -> list[str]:
    func = entry.obj
    problems = []
    expected = _signature_names(func)
    documented = _names(doc["Parameters"])
    if expected and not doc["Parameters"]:
        problems.append(f"no Parameters section (signature: {', '.join(sorted(expected))})")
    elif expected != documented:
        extra, missing = sorted(documented - expected), sorted(expected - documented)
        problems.append(f"Parameters section does not match the signature: missing {missing}, not in signature {extra}")
    if _returns_value(func) and not (doc["Returns"] or doc["Yields"]):
        problems.append("no Returns section (the call returns a value)")
    problems += _check_raises(doc, _raised(func), "the code")
    return problems


def _check_class(entry: Entry, doc: NumpyDocString) -> list[str]:
    cls = entry.obj
    problems = []
    if dataclasses.is_dataclass(cls):
        fields = {f.name for f in dataclasses.fields(cls)}
        properties = {n for n, a in vars(cls).items() if isinstance(a, property)}
        documented = _names(doc["Attributes"])
        if not doc["Attributes"]:
            problems.append(f"no Attributes section (fields: {', '.join(sorted(fields))})")
        elif not fields <= documented or not documented <= fields | properties:
            problems.append(
                "Attributes section does not match the fields: "
                f"missing {sorted(fields - documented)}, not a field {sorted(documented - fields - properties)}"
            )
    elif _is_protocol(cls):
        return problems  # an interface: no constructor of its own
    else:
        init_params = _signature_names(cls.__init__) - {"*args", "**kwargs"} if "__init__" in vars(cls) else set()
        if init_params and _names(doc["Parameters"]) != init_params:
            problems.append(f"Parameters section does not match __init__: {sorted(init_params)}")
    raised: set[str] = set()
    for method in ("__init__", "__post_init__"):
        code = vars(cls).get(method)
        if code is not None and not (method == "__init__" and dataclasses.is_dataclass(cls)):  # generated: no source
            raised |= _raised(code)
    problems += _check_raises(doc, raised, "the constructor")
    return problems


def docstring_problems(entry: Entry) -> list[str]:
    """What the docstring of ``entry`` lacks, one message per missing or wrong section."""
    obj = entry.obj.fget if entry.kind == "property" else entry.obj
    if not inspect.getdoc(obj):
        return ["no docstring"]
    doc = NumpyDocString(inspect.getdoc(obj))
    problems = [] if "".join(doc["Summary"]).strip() else ["empty summary"]
    if entry.kind == "class":
        problems += _check_class(entry, doc)
    elif entry.kind in ("function", "method"):
        problems += _check_callable(entry, doc)
    is_protocol = entry.protocol_member or (entry.kind == "class" and _is_protocol(entry.obj))
    if not is_protocol and not doc["Examples"]:
        problems.append("no Examples section")
    return problems


def test_the_public_api_is_the_four_faces_and_every_module_says_what_it_is():
    with_all = sorted(m.__name__ for m in MODULES if "__all__" in vars(m))
    assert with_all == sorted(FACES), "only the four faces declare an API (__all__); the rest is private"
    assert sum(len(importlib.import_module(f).__all__) for f in FACES) < 200, "the public API has grown past a glance"
    undocumented = [m.__name__ for m in MODULES if not (m.__doc__ or "").strip()]
    assert not undocumented, f"modules without a docstring: {undocumented}"


def test_the_api_walk_finds_the_documented_objects():
    """A guard on the discovery itself: it must see functions, classes, methods and properties of every face."""
    names = {e.name for e in API}
    for expected in (
        "railride.comfort.comfort_index",
        "railride.vehicle.Vehicle",
        "railride.vehicle.Vehicle.replace",
        "railride.vehicle.Vehicle.a_c",
        "railride.beam.first_free_free_root",  # behind functools.cache
        "railride.results.results.fig12_data",
        "railride.figures.results.plot_fig12",
        "railride.claims.registry.evaluate",
        "railride.results.base.Evidence.compute",
    ):
        assert expected in names
    assert {e.kind for e in API} == {"function", "method", "class", "property"}


@pytest.mark.parametrize("entry", API, ids=[e.name for e in API])
def test_public_docstring_has_the_numpydoc_sections(entry):
    problems = docstring_problems(entry)
    assert not problems, f"{entry.name} ({entry.kind}): " + "; ".join(problems)


# numpy's own defaults, so that an example's printed array does not depend on what ran before it
NUMPY_PRINT_DEFAULTS = dict(
    precision=8, threshold=1000, edgeitems=3, linewidth=75, suppress=False,
    nanstr="nan", infstr="inf", sign="-", floatmode="maxprec", legacy=False,
)  # fmt: skip


def test_every_docstring_example_runs_as_a_doctest():
    failures = []
    attempted = 0
    finder = doctest.DocTestFinder()
    flags = doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS
    for module in MODULES:
        runner = doctest.DocTestRunner(optionflags=flags)
        for test in finder.find(module, globs={}):  # as a reader runs it: nothing but what it imports
            with np.printoptions(**NUMPY_PRINT_DEFAULTS):
                output: list[str] = []
                result = runner.run(test, out=output.append, clear_globs=True)
            attempted += result.attempted
            if result.failed:
                failures.append("".join(output))
    assert attempted > 0, "no doctest example was found"
    assert not failures, f"{len(failures)} docstring(s) with failing examples:\n" + "\n".join(failures)


def _imported_names(source: str) -> list[str]:
    """The names an example's import statement binds (``import a.b`` binds ``a``)."""
    tree = ast.parse(source)
    return [(alias.asname or alias.name).split(".")[0] for node in tree.body for alias in getattr(node, "names", [])]


def test_every_example_uses_what_it_imports():
    """The other half of running from empty globals: an import the example never uses is noise to a reader."""
    unused = []
    for module in MODULES:
        for test in doctest.DocTestFinder().find(module, globs={}):
            sources = [e.source for e in test.examples]
            imports = [s for s in sources if isinstance(ast.parse(s).body[0], (ast.Import, ast.ImportFrom))]
            rest = "\n".join(s for s in sources if s not in imports)
            used = {n.id for n in ast.walk(ast.parse(rest)) if isinstance(n, ast.Name)}
            unused += [f"{test.name}: {name}" for s in imports for name in _imported_names(s) if name not in used]
    assert not unused, "examples importing what they do not use:\n" + "\n".join(unused)
