"""Errors that the command line reports as a message and exit status 2."""


class RotorcueError(ValueError):
    """A user-facing error: bad parameter, bad input file, solver failure."""


def out_of_range(name, value, valid):
    """Build the standard error for a parameter outside its valid range.

    Parameters
    ----------
    name : str
        Parameter name as the user wrote it (file key, CLI option).
    value : object
        The offending value.
    valid : str
        Human-readable valid range, e.g. ``"> 0"`` or ``"0 <= mu <= 0.3"``.
    """
    return RotorcueError(f"{name} = {value!r} is out of range; valid: {valid}")
