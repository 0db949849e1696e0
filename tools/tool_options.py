"""Command-line checks shared by the tools: argparse types with their ranges, and outputs that
may not be inputs.

Every option of a tool is parsed by one of the types here (or by a choice): a value out of its
range is refused by argparse with a message and exit status 2, never a traceback. Numbers
must be finite where a finite number is meant (nan and inf are refused).

    parser = tool_options.parser(description="...")
    parser.add_argument("--window", type=tool_options.fraction_open, default=0.2)
    parser.add_argument("--csv", type=tool_options.writable_output)
    args = parser.parse_args(argv)
    tool_options.check_outputs(parser, [("--csv", args.csv)], [("manifest", args.manifest)])
"""
import argparse
import math
import os
import re

# Negative numbers as option values: argparse only takes "-1" and "-0.5" as values (anything
# else starting with "-" is an option), so "--min -1e5" or "--min -inf" would be "expected one
# argument". The tools have no option that looks like a number, so every number is a value.
_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$",
                              re.IGNORECASE)
COLUMN_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_\[\].]*$")  # a thermo column name


def parser(**kwargs):
    """An ArgumentParser that takes any negative number (-1e5, -inf) as an option's value."""
    result = argparse.ArgumentParser(**kwargs)
    result._negative_number_matcher = _NEGATIVE_NUMBER
    return result


def _typed(name, check):
    check.__name__ = name  # argparse names the type in some of its messages
    return check


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def _finite(text):
    value = _number(text)
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be a finite number (got {text})")
    return value


def float_range(low=None, high=None, low_open=False, high_open=False, name=None):
    """A type: a finite float in the interval given (None: unbounded on that side)."""
    if low is not None and high is not None:
        span = (f"in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}")
    elif low is not None:
        span = f"{'>' if low_open else '>='} {low:g}"
    elif high is not None:
        span = f"{'<' if high_open else '<='} {high:g}"
    else:
        span = "finite"

    def check(text):
        value = _finite(text)
        below = low is not None and (value < low or low_open and value == low)
        above = high is not None and (value > high or high_open and value == high)
        if below or above:
            raise argparse.ArgumentTypeError(f"must be a number {span} (got {text})")
        return value

    return _typed(name or f"number {span}", check)


finite_float = _typed("finite_float", _finite)
positive_float = float_range(0.0, low_open=True, name="positive_float")
non_negative_float = float_range(0.0, name="non_negative_float")
fraction_open = float_range(0.0, 1.0, True, True, name="fraction_open")  # (0, 1)
fraction_from_zero = float_range(0.0, 1.0, False, True, name="fraction_from_zero")  # [0, 1)


def int_range(low=None, high=None):
    """A type: an integer from low to high (None: unbounded on that side)."""
    def check(text):
        try:
            value = int(text)
        except (TypeError, ValueError):
            raise argparse.ArgumentTypeError(f"'{text}' is not an integer") from None
        if low is not None and value < low or high is not None and value > high:
            if high is None:
                raise argparse.ArgumentTypeError(f"must be an integer >= {low} (got {text})")
            if low is None:
                raise argparse.ArgumentTypeError(f"must be an integer <= {high} (got {text})")
            raise argparse.ArgumentTypeError(f"must be an integer from {low} to {high} "
                                             f"(got {text})")
        return value

    return _typed(f"integer from {low} to {high}", check)


def int_at_least(low):
    return int_range(low)


any_int = int_range()


def existing_file(text):
    """An input file: it must exist and be a file."""
    if not os.path.exists(text):
        raise argparse.ArgumentTypeError(f"no such file '{text}'")
    if not os.path.isfile(text):
        raise argparse.ArgumentTypeError(f"'{text}' is not a file")
    return text


def existing_folder(text):
    """A folder that must exist already."""
    if not os.path.isdir(text):
        raise argparse.ArgumentTypeError(f"'{text}': no such folder")
    return text


def _parent_exists(text, what):
    parent = os.path.dirname(os.path.abspath(text))
    if not os.path.isdir(parent):
        raise argparse.ArgumentTypeError(
            f"the folder of the {what} '{text}' does not exist ({parent})")


def writable_output(text):
    """A file to write: not empty, not a folder, in a folder that exists."""
    if not text:
        raise argparse.ArgumentTypeError("an empty file name")
    if os.path.isdir(text):
        raise argparse.ArgumentTypeError(f"'{text}' is a folder, not a file")
    _parent_exists(text, "output")
    return text


def image_output(text):
    """An image file to write (writable_output) of a format matplotlib writes, by its extension
    (none: PNG)."""
    writable_output(text)
    extension = os.path.splitext(text)[1][1:].lower()
    if extension:
        from matplotlib.backend_bases import FigureCanvasBase

        formats = FigureCanvasBase.get_supported_filetypes()
        if extension not in formats:
            raise argparse.ArgumentTypeError(
                f"'{text}': matplotlib writes no .{extension} images "
                f"(formats: {', '.join(sorted(formats))})")
    return text


def output_folder(text):
    """A folder to write into: an existing folder, or a new one in a folder that exists."""
    if not text:
        raise argparse.ArgumentTypeError("an empty folder name")
    if os.path.exists(text) and not os.path.isdir(text):
        raise argparse.ArgumentTypeError(f"'{text}' exists and is not a folder")
    if not os.path.isdir(text):
        _parent_exists(text, "output folder")
    return text


def colormap_name(text):
    """The name of a matplotlib colour map."""
    import matplotlib

    if text not in matplotlib.colormaps:
        close = [n for n in sorted(matplotlib.colormaps) if n.lower() == text.lower()]
        hint = f" (did you mean {close[0]}?)" if close else \
            " (see matplotlib's colour maps: viridis, plasma, inferno, magma, cividis, ...)"
        raise argparse.ArgumentTypeError(f"unknown colour map '{text}'{hint}")
    return text


def column_name(text):
    """A thermo column name (letters, digits, _ [ ] ., not starting with a digit)."""
    if not COLUMN_NAME.match(text) or _is_number(text):
        raise argparse.ArgumentTypeError(f"'{text}' is not a column name")
    return text


def word(text):
    """One word (no blanks), e.g. a stage or a cell array name."""
    if not text or text.split() != [text]:
        raise argparse.ArgumentTypeError(f"'{text}' is not one word")
    return text


def label(text):
    """A legend label: any non-blank text on one line."""
    if not text.strip() or "\n" in text:
        raise argparse.ArgumentTypeError(f"{text!r} is not a label (non-blank, one line)")
    return text


def same_file(a, b):
    """True when the paths a and b name the same file: the same normalised absolute path (also
    when neither exists yet), through symbolic links, or the same file by hard link."""
    if os.path.realpath(os.path.abspath(a)) == os.path.realpath(os.path.abspath(b)):
        return True
    try:
        return os.path.samefile(a, b)
    except OSError:  # one of them does not exist: not the same file
        return False


def output_clash(outputs, inputs):
    """The first clash of an output with an input or with another output, as a message naming
    both, or None. outputs and inputs: lists of (label, path); a path None is skipped."""
    outputs = [(label, path) for label, path in outputs if path]
    inputs = [(label, path) for label, path in inputs if path]
    for label, path in outputs:
        for other_label, other in inputs:
            if same_file(path, other):
                return (f"the output {label} '{path}' is the input {other_label} '{other}': "
                        "an output may not overwrite an input")
    for k, (label, path) in enumerate(outputs):
        for other_label, other in outputs[k + 1:]:
            if same_file(path, other):
                return (f"the output {label} '{path}' is also the output {other_label} "
                        f"'{other}': each output needs its own file")
    return None


def check_outputs(parser, outputs, inputs):
    """Exit 2 (parser.error) when an output is the same file as an input or another output."""
    clash = output_clash(outputs, inputs)
    if clash is not None:
        parser.error(clash)
