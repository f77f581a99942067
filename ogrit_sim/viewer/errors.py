"""The viewer's error: bad input to a view (a missing episode file, an ego not in the data, ...)."""

from __future__ import annotations

from recognizer.errors import UserError


class ViewerError(UserError):
    """A view cannot be built from what was given (one line, exit code 2 on the command line)."""


__all__ = ["ViewerError"]
