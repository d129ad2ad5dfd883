"""The exceptions of the linksyn package."""

from __future__ import annotations

from typing import Optional


class ProblemError(ValueError):
    """A mistake in a problem file, worded as the ``linksyn`` CLI prints it.

    ``str(error)`` is the CLI's message (``file:line:column: field: message``, and a
    ``help:`` line when there is a hint). The parts are attributes: ``file``, ``line`` and
    ``column`` (1-based; 0 when the file could not be read), ``field`` (a path such as
    ``bodies[1].displacements``, empty for TOML syntax errors), ``kind`` (e.g.
    ``"WrongLength"``), ``message`` and ``help`` (or None).
    """

    def __init__(
        self,
        text: str,
        file: str,
        line: int,
        column: int,
        field: str,
        kind: str,
        message: str,
        help: Optional[str],
    ) -> None:
        super().__init__(text)
        self.file = file
        self.line = line
        self.column = column
        self.field = field
        self.kind = kind
        self.message = message
        self.help = help


class Interrupted(KeyboardInterrupt):
    """Ctrl-C during ``Problem.synth``: the alternatives that had finished are in
    ``results`` (a ``linksyn.Results`` with ``complete == False``); with ``out=DIR`` they
    were written there too. It is a KeyboardInterrupt, so ``except KeyboardInterrupt``
    catches it."""

    def __init__(self, message: str, results: "object") -> None:
        super().__init__(message)
        self.results = results
