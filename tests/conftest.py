import shutil
from pathlib import Path

import pytest

from afcs.scenarios.qballx4 import hover_simulation

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture
def repo():
    return REPO


@pytest.fixture
def hover():
    """Factory of a Qball-X4 at height h with the four PWMs at m g / (4 K), not yet run."""
    return hover_simulation


@pytest.fixture
def afcs_cli(capfd):
    """The ``afcs`` command's entry point run in this process, as ``subprocess.run`` returns it (``returncode``,
    ``stdout``, ``stderr``): for the tests whose claim is the command's output and exit status, not its
    process (a subprocess pays a second of imports). The output is taken at the file descriptors, so what
    JSBSim's C++ prints is in it, and each warning raised is a line of stderr, as it would be printed."""
    import subprocess
    import warnings

    from afcs import cli

    def run(*args):
        capfd.readouterr()
        with warnings.catch_warnings(record=True) as caught:
            # a fresh interpreter's filters: what `python -m afcs.cli` would print
            warnings.simplefilter("default")
            for quiet in (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning):
                warnings.simplefilter("ignore", quiet)
            rc = cli.main(list(args))
        out, err = capfd.readouterr()
        err += "".join(f"{w.category.__name__}: {w.message}\n" for w in caught)
        return subprocess.CompletedProcess(["afcs", *args], rc, out, err)

    return run


@pytest.fixture
def jsbsim_cli():
    exe = shutil.which("jsbsim")
    if exe is None:
        import sys

        exe = str(Path(sys.executable).with_name("jsbsim"))
    return exe


#: Modules whose tests fly long closed-loop runs (10-40 s each), scheduled first: with both cores
#: busy on them from the start, the suite does not end on one core finishing a long run alone.
LONG = ("tests/scenarios/test_recover_ftc.py", "tests/laws/test_mpc.py", "tests/laws/test_feedforward.py",
        "tests/vehicles/test_fa18aaw.py", "tests/test_campaign.py", "tests/scenarios/test_ch47_cable_failure.py")


def pytest_collection_modifyitems(config, items):
    def rank(item):
        path = item.nodeid.split("::")[0]
        return LONG.index(path) if path in LONG else len(LONG)

    items.sort(key=rank)       # stable: the order within a module, and of the others, is kept
