"""The documented exception types of heliflight's API.

Every error a user can cause by bad input is a subclass of ``ValueError`` whose message is one
line naming the file, field or option, the value and what was expected:

- ``InputError``: a bad argument, option, input specification or output path.
- ``AircraftFileError``: an aircraft file that cannot be used (heliflight.aircraft).
- ``ResultFileError``: a result file that is not a valid heliflight result (heliflight.results_io).

The numerical outcomes are their own types: ``heliflight.trim.TrimError`` (a trim that did not
converge, or one the aircraft cannot fly: beyond its control travel or its power) and
``heliflight.simulate.SimulationDiverged`` (a run that left the model's range).
"""


class InputError(ValueError):
    """A bad argument, option, input specification or output path (one-line message)."""


class AircraftFileError(InputError):
    """An aircraft file that cannot be used; the message names the file, field and value."""


class ResultFileError(InputError):
    """A result file that cannot be read back; the message names the file and what is wrong."""


class AircraftWarning(UserWarning):
    """An aircraft value outside its usual range (loaded anyway); the message names the file,
    the field, the value and the usual range."""


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM arrived (the signal number in ``signum``)."""

    def __init__(self, signum: int):
        super().__init__(f"interrupted by signal {signum}")
        self.signum = signum


__all__ = ["AircraftFileError", "AircraftWarning", "InputError", "Interrupted", "ResultFileError"]
