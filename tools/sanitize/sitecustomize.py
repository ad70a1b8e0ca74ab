"""Python start-up hook of `./convoy test --sanitize` (tools/sanitize is put on PYTHONPATH).

Sanitized processes run several times slower (the camera renderer: 59 ms a frame instead of 11 ms,
against a 33 ms budget at 30 Hz), so the simulation is slowed down instead, and the wall-clock
limits stretched, when (and only when) a process imports roslaunch (roslaunch.core, roslaunch.xmlloader):
  - CONVOY_SIM_RATE_SCALE: the value of every launch-file <param> named rate_factor (the world's
    sim s per wall s, and the tests' copies of it) is multiplied by it: each sim second gets more
    wall time, the pipeline keeps up as it does uninstrumented, and the sim-time behaviour is the same;
    replay.launch's default playback speed likewise;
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


def _patch_core(core):
    time_scale = _env_scale("CONVOY_TEST_TIME_SCALE")
    if time_scale:
        test_init = core.Test.__init__

        def init_test(self, *args, **kwargs):
            test_init(self, *args, **kwargs)
            self.time_limit = self.time_limit * time_scale

        core.Test.__init__ = init_test


def _patch_xmlloader(xmlloader):
    rate_scale = _env_scale("CONVOY_SIM_RATE_SCALE")
    if rate_scale:
        # the value of each <param> tag, computed once per tag (Param objects are copied around)
        param_value = xmlloader.XmlLoader.param_value

        def scaled_param_value(self, verbose, name, ptype, *args, **kwargs):
            value = param_value(self, verbose, name, ptype, *args, **kwargs)
            # a positive rate factor only: -1 means "the scenario's" (run_scenario.py passes that explicitly)
            if name.rsplit("/", 1)[-1].lstrip("~") == "rate_factor" and type(value) in (int, float) and value > 0:
                value = float(value) * rate_scale
            return value

        xmlloader.XmlLoader.param_value = scaled_param_value

        # replay.launch's playback speed (arg rate, default 1.0: rosbag play -r): a bag recorded at the
        # scaled rate is replayed at it too, so both runs give the pipeline the same wall time per sim
        # second (the replay test compares them frame by frame); a rate:= given on the command line wins
        arg_tag = xmlloader.XmlLoader._arg_tag

        def scaled_arg_tag(self, tag, context, *args, **kwargs):
            filename = getattr(context, "filename", "") or ""
            if (filename.endswith("/launch/replay.launch") and tag.getAttribute("name") == "rate"
                    and tag.hasAttribute("default")):
                try:
                    tag.setAttribute("default", repr(float(tag.getAttribute("default")) * rate_scale))
                except ValueError:
                    pass
            return arg_tag(self, tag, context, *args, **kwargs)

        xmlloader.XmlLoader._arg_tag = scaled_arg_tag


_PATCHES = {"roslaunch.core": _patch_core, "roslaunch.xmlloader": _patch_xmlloader}


class _Loader(importlib.abc.Loader):
    def __init__(self, inner, patch):
        self._inner = inner
        self._patch = patch

    def create_module(self, spec):
        return self._inner.create_module(spec)

    def exec_module(self, module):
        self._inner.exec_module(module)
        self._patch(module)


class _Finder(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name not in _PATCHES:
            return None
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is not None and spec.loader is not None:
            spec.loader = _Loader(spec.loader, _PATCHES[name])
        return spec


_debian_sitecustomize()
if _env_scale("CONVOY_TEST_TIME_SCALE") or _env_scale("CONVOY_SIM_RATE_SCALE"):
    sys.meta_path.insert(0, _Finder())
