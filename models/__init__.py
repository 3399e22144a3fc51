"""Robot and environment model files (SDFormat), and how to load them offline."""

import os
from pathlib import Path

from pydrake.multibody.parsing import Parser

MODELS = Path(__file__).resolve().parent


def model_file(name):
    """The path of models/NAME.sdf."""
    path = MODELS / f"{name}.sdf"
    if not path.is_file():
        raise FileNotFoundError(f"no model file {path}")
    return str(path)


def offline_parser(plant):
    """A Parser that cannot reach the network.

    Parser's default PackageMap registers the remote `drake_models` package,
    and PackageMap refuses that registration while DRAKE_ALLOW_NETWORK (set to
    "meshcat" by this project) excludes "package_map", so Parser(plant)
    raises. Registering downloads nothing (fetching happens only when a
    package path is resolved), so the policy is widened for the constructor
    alone and the remote package is then removed: a stray
    package://drake_models URI fails instead of downloading, and none of the
    project's files uses one."""
    saved = os.environ.get("DRAKE_ALLOW_NETWORK")
    if saved:
        os.environ["DRAKE_ALLOW_NETWORK"] = saved + ":package_map"
    try:
        parser = Parser(plant)
    finally:
        if saved:
            os.environ["DRAKE_ALLOW_NETWORK"] = saved
    if parser.package_map().Contains("drake_models"):
        parser.package_map().Remove("drake_models")
    return parser
