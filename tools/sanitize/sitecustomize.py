"""Python start-up hook of `./convoy test --sanitize` (tools/sanitize is put on PYTHONPATH).

Sanitized processes run 2-3x slower, so every rostest <test time-limit="..."> is multiplied by
CONVOY_TEST_TIME_SCALE: when (and only when) a process imports roslaunch.core, its Test class is
patched. Nothing else changes; without CONVOY_TEST_TIME_SCALE this file does nothing.
Debian's own sitecustomize (the apport hook) is shadowed by this one and run from here.
"""
import importlib.abc
import importlib.machinery
import os
import sys


def _debian_sitecustomize():
    try:
        import apport_python_hook  # what /etc/python3.11/sitecustomize.py does
    except ImportError:
        return
    apport_python_hook.install()


def _patch(core, scale):
    original = core.Test.__init__

    def init(self, *args, **kwargs):
        original(self, *args, **kwargs)
        self.time_limit = self.time_limit * scale

    core.Test.__init__ = init


class _Loader(importlib.abc.Loader):
    def __init__(self, inner, scale):
        self._inner = inner
        self._scale = scale

    def create_module(self, spec):
        return self._inner.create_module(spec)

    def exec_module(self, module):
        self._inner.exec_module(module)
        _patch(module, self._scale)


class _Finder(importlib.abc.MetaPathFinder):
    def __init__(self, scale):
        self._scale = scale

    def find_spec(self, name, path, target=None):
        if name != "roslaunch.core":
            return None
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is not None and spec.loader is not None:
            spec.loader = _Loader(spec.loader, self._scale)
        return spec


_debian_sitecustomize()
try:
    _scale = float(os.environ.get("CONVOY_TEST_TIME_SCALE", ""))
except ValueError:
    _scale = None
if _scale and _scale > 0:
    sys.meta_path.insert(0, _Finder(_scale))
