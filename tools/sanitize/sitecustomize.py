"""Python start-up hook of `./convoy test --sanitize` (tools/sanitize is put on PYTHONPATH).

Sanitized processes run several times slower (the camera renderer: 59 ms a frame instead of 11 ms,
against a 33 ms budget at 30 Hz), so the simulation is slowed down instead, and the wall-clock
limits stretched, when (and only when) a process imports roslaunch.core:
  - CONVOY_SIM_RATE_SCALE: every launch-file <param> named rate_factor (the world's sim s per wall
    s, and the tests' copies of it) is multiplied by it: each sim second gets more wall time, the
    pipeline keeps up as it does uninstrumented, and the sim-time behaviour is the same;
  - CONVOY_TEST_TIME_SCALE: every rostest <test time-limit="..."> is multiplied by it.
Without these variables this file does nothing. Debian's own sitecustomize (the apport hook) is
shadowed by this one and run from here.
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


def _env_scale(name):
    try:
        value = float(os.environ.get(name, ""))
    except ValueError:
        return None
    return value if value > 0 else None


def _patch(core):
    time_scale = _env_scale("CONVOY_TEST_TIME_SCALE")
    rate_scale = _env_scale("CONVOY_SIM_RATE_SCALE")
    if time_scale:
        test_init = core.Test.__init__

        def init_test(self, *args, **kwargs):
            test_init(self, *args, **kwargs)
            self.time_limit = self.time_limit * time_scale

        core.Test.__init__ = init_test
    if rate_scale:
        param_init = core.Param.__init__

        def init_param(self, key, value):
            param_init(self, key, value)
            # a positive rate factor only: -1 means "the scenario's" (run_scenario.py passes that explicitly)
            if self.key.rsplit("/", 1)[-1] == "rate_factor" and type(value) in (int, float) and value > 0:
                self.value = float(value) * rate_scale

        core.Param.__init__ = init_param


class _Loader(importlib.abc.Loader):
    def __init__(self, inner):
        self._inner = inner

    def create_module(self, spec):
        return self._inner.create_module(spec)

    def exec_module(self, module):
        self._inner.exec_module(module)
        _patch(module)


class _Finder(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name != "roslaunch.core":
            return None
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is not None and spec.loader is not None:
            spec.loader = _Loader(spec.loader)
        return spec


_debian_sitecustomize()
if _env_scale("CONVOY_TEST_TIME_SCALE") or _env_scale("CONVOY_SIM_RATE_SCALE"):
    sys.meta_path.insert(0, _Finder())
