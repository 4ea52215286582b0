"""The errors of obs_track's Python interface, one class per meaning of the command line's exit
codes (docs/reference/exit-codes.md). Each carries the command line's message, word for word:
``str(e)`` is what ``obs_track`` would print on stderr (one line per problem), ``e.errors`` the
lines, ``e.exit_code`` the code the command line would exit with."""


class Error(RuntimeError):
    """Base class: something obs_track refused or could not do."""

    exit_code = 1

    def __init__(self, message, errors=None):
        super().__init__(message)
        self.errors = list(errors) if errors is not None else str(message).splitlines()


class OutputError(Error):
    """Exit code 1: an output could not be written."""

    exit_code = 1


class BadInputError(Error, ValueError):
    """Exit code 2: bad input (scenario file, ``set`` value, argument, or a limit exceeded)."""

    exit_code = 2


class RunFailedError(Error):
    """Exit code 3: a run failed (integrator or solver failure, non-finite values)."""

    exit_code = 3
