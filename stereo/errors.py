"""The project's exception types: errors a user can cause.

The CLI catches :class:`StereonavError`, prints its message on one line and exits with status 2.
Every message names the file, field or value that is wrong. Anything else that escapes is a bug
and keeps its traceback.
"""


class StereonavError(Exception):
    """Base class of every error a user can cause."""


class InputFileError(StereonavError):
    """A file is missing, unreadable or not of the expected kind (names the path)."""


class ConfigError(StereonavError):
    """A configuration or scenario file is invalid (names file, field path and value)."""


class ImageSizeError(StereonavError):
    """Images differ in size from each other or from the calibration."""


class CalibrationError(StereonavError):
    """Calibration failed or produced a result that fails a sanity check."""


class PlanningError(StereonavError):
    """A planning request cannot be served (start or goal off the map or in an obstacle...)."""


class HardwareError(StereonavError):
    """A camera, GPIO pin or motor is missing or misbehaves."""


class RenderError(StereonavError):
    """No OpenGL backend could be loaded for headless rendering."""


class OutputError(InputFileError, OSError):
    """An output location is of the wrong kind or cannot be written (names the path and the
    option or the OS reason: ``out/calib.yaml: cannot write: No space left on device``).

    Also an OSError — with the OS's ``errno`` and ``strerror`` when it came from one — so code
    that handled the OSError of a write still does; ``str()`` is the message alone."""

    def __init__(self, message: str, errno: int | None = None,
                 strerror: str | None = None) -> None:
        super().__init__(message)
        self.errno, self.strerror = errno, strerror

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""
