"""The report's user errors."""


class ReportError(Exception):
    """A user error: bad input file or option. main() prints it and exits 1."""


class BagInputUnavailable(ReportError):
    """Raised by load_bag() when rosbag cannot be imported (python3-rosbag not installed)."""
