"""Which build of the package a Python test runs against.

The devel space of the catkin environment the test runs in (catkin's run_tests runs every test
under its devel space's env.sh; by hand, `source <devel>/setup.bash`): the first workspace on
CMAKE_PREFIX_PATH that holds the package's programs. In a catkin workspace that is
<ws>/devel, not this checkout's build/devel, which is only the fallback when no catkin
environment is set (a test run by hand from the checkout)."""
import os

PKG = "free_azimuth_ins"


def devel_prefix(root):
    """The devel (or install) prefix to use; root: the package's source directory."""
    for p in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        if p and os.path.isfile(os.path.join(p, ".catkin")) and os.path.isfile(
                os.path.join(p, "lib", PKG, "simulate_library")):
            return p
    return os.path.join(root, "build", "devel")
