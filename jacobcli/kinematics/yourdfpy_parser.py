"""yourdfpy's URDF parser and model, without the mesh machinery its import pulls in.

``import yourdfpy`` imports ``trimesh`` whole (and through it scipy and networkx): 0.5-1 s
of CPU and ~100 MiB, for a rule that reads only joints and link names. What jacob's second
parser uses of yourdfpy is its module ``yourdfpy/urdf.py``, unmodified: the model classes
(``Robot``, ``Link``, ``Joint``, ``Mimic``), the parser (``URDF._parse_robot``, which reads
origins with ``trimesh.transformations.compose_matrix``) and the ``URDF`` class built without
a scene (its joint maps and actuated joints). Of trimesh it needs ``trimesh.transformations``
(plus the helper modules that one imports: ``typed``, ``util``, ``iteration``), which holds
every formula yourdfpy's kinematics uses.

:func:`yourdfpy_urdf` loads those files as they are, from the installed packages, under
private module names (``jacobcli.kinematics._yourdfpy_urdf``, ``_yourdfpy_trimesh.*``): while
``yourdfpy/urdf.py`` runs, ``import trimesh`` is answered by a stand-in package that holds the real
``trimesh.transformations`` and nothing else is imported. Anything else of trimesh that code
ever asks for (a scene, a mesh loader) is imported from the real trimesh at that moment. When
``yourdfpy`` itself is already imported, or the files are not where a regular installation
puts them, the real ``yourdfpy.urdf`` is used instead: the same code either way.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
import threading
from pathlib import Path
from types import ModuleType
from typing import Any

PRIVATE = "jacobcli.kinematics._yourdfpy_"
"""Prefix of the private module names the files are loaded under."""
_MESHLESS_TRIMESH = f"{PRIVATE}trimesh"
_URDF = f"{PRIVATE}urdf"
_lock = threading.Lock()


class _TrimeshStandIn(ModuleType):
    """``trimesh`` as yourdfpy's module sees it: the real ``transformations``, the rest lazily.

    While yourdfpy's module body runs, the names it evaluates in annotations
    (``trimesh.Trimesh``, ``trimesh.Scene``) are placeholders; afterwards any attribute other
    than ``transformations`` comes from the real trimesh, imported then.
    """

    loading = True

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)
        if self.loading:
            return type(name, (), {"__module__": "trimesh"})
        real = importlib.import_module("trimesh")
        return getattr(real, name)


def yourdfpy_urdf() -> ModuleType:
    """yourdfpy's ``urdf`` module (``URDF``, ``Robot``, ``Joint``...), without trimesh's meshes."""
    loaded = sys.modules.get("yourdfpy.urdf") or sys.modules.get(_URDF)
    if loaded is not None:
        return loaded
    with _lock:
        loaded = sys.modules.get("yourdfpy.urdf") or sys.modules.get(_URDF)
        if loaded is not None:
            return loaded
        try:
            return _load_meshless()
        except (ImportError, OSError, AttributeError):  # an unusual installation: the real one
            for name in [n for n in sys.modules if n.startswith(PRIVATE)]:
                del sys.modules[name]
            return importlib.import_module("yourdfpy.urdf")


def _package_directory(name: str) -> Path:
    spec = importlib.util.find_spec(name)  # finds without importing a top-level package
    if spec is None or not spec.submodule_search_locations:
        raise ImportError(f"{name} is not installed as a package")
    return Path(next(iter(spec.submodule_search_locations)))


def _load_meshless() -> ModuleType:
    urdf_file = _package_directory("yourdfpy") / "urdf.py"
    stand_in = _TrimeshStandIn(_MESHLESS_TRIMESH)
    stand_in.__path__ = [str(_package_directory("trimesh"))]
    sys.modules[_MESHLESS_TRIMESH] = stand_in
    transformations = importlib.import_module(f"{_MESHLESS_TRIMESH}.transformations")
    stand_in.transformations = transformations  # type: ignore[attr-defined]
    spec = importlib.util.spec_from_file_location(_URDF, urdf_file)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot load {urdf_file}")
    module = importlib.util.module_from_spec(spec)
    borrowed = {name: sys.modules.get(name) for name in ("trimesh", "trimesh.transformations")}
    sys.modules["trimesh"] = stand_in
    sys.modules["trimesh.transformations"] = transformations
    sys.modules[_URDF] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        del sys.modules[_URDF]
        raise
    finally:
        for name, previous in borrowed.items():
            if previous is None:
                sys.modules.pop(name, None)
            else:
                sys.modules[name] = previous
        stand_in.loading = False
    return module
