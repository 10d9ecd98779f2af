"""Common behaviour of the command-line tools: input errors are one line
``<program>: error: <file>: <what>`` on stderr and exit status 1, never a traceback."""
import sys

from .reference import ReferenceFormatError
from .run import AnalysisInputError


def guarded(program, main, argv=None):
    """Run ``main(argv)``; report input errors as ``<program>: error: ...`` and return 1."""
    try:
        return main(argv) or 0
    except (AnalysisInputError, ReferenceFormatError) as error:
        print(f"{program}: error: {error}", file=sys.stderr)
        return 1
