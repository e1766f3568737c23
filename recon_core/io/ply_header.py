"""PLY header parsing and the byte layout of binary elements.

The format (Turk, "The PLY Polygon File Format", 1994; the Stanford range-grid
variant adds ``element range_grid`` and ``obj_info`` lines)::

    ply
    format ascii|binary_little_endian|binary_big_endian 1.0
    comment ... / obj_info <key> <value>
    element <name> <count>
    property <type> <name>
    property list <count type> <item type> <name>
    end_header

We parse the header ourselves (no Open3D) so that the vertex block can be read by a
single numpy cast and a bad header gives a precise error.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .tokens import orbit

PLY_TYPES: dict[str, str] = {
    "char": "i1",
    "int8": "i1",
    "uchar": "u1",
    "uint8": "u1",
    "short": "i2",
    "int16": "i2",
    "ushort": "u2",
    "uint16": "u2",
    "int": "i4",
    "int32": "i4",
    "uint": "u4",
    "uint32": "u4",
    "float": "f4",
    "float32": "f4",
    "double": "f8",
    "float64": "f8",
}
ENCODINGS = {"ascii": "", "binary_little_endian": "<", "binary_big_endian": ">"}
MAX_HEADER = 1 << 20


class PlyFormatError(ValueError):
    """A malformed PLY header or body (the reader turns it into ScanReadError)."""


@dataclass(frozen=True)
class PlyProperty:
    name: str
    dtype: np.dtype  # the value type (item type of a list)
    count_dtype: np.dtype | None = None  # set for list properties

    @property
    def is_list(self) -> bool:
        return self.count_dtype is not None


@dataclass(frozen=True)
class PlyElement:
    name: str
    count: int
    props: tuple[PlyProperty, ...]

    @property
    def is_fixed(self) -> bool:
        return not any(p.is_list for p in self.props)

    def record_dtype(self) -> np.dtype:
        """The packed structured dtype of one record (fixed-size elements only)."""
        return np.dtype([(p.name, p.dtype) for p in self.props])


@dataclass(frozen=True)
class PlyHeader:
    encoding: str  # "ascii" | "binary_little_endian" | "binary_big_endian"
    elements: tuple[PlyElement, ...]
    data_offset: int
    comments: tuple[str, ...] = ()
    obj_info: dict[str, str] = field(default_factory=dict)

    def element(self, name: str) -> PlyElement | None:
        return next((e for e in self.elements if e.name == name), None)


def parse_header(buf: bytes | memoryview) -> PlyHeader:
    """Parse the header at the start of ``buf``; raise PlyFormatError when malformed."""
    end = -1
    for window in (1 << 12, 1 << 16, MAX_HEADER):  # headers are small: look close first
        head = bytes(buf[:window])
        if not (head.startswith(b"ply\n") or head.startswith(b"ply\r\n")):
            raise PlyFormatError("wrong magic: a PLY file starts with 'ply'")
        for marker in (b"\nend_header\n", b"\nend_header\r\n", b"\rend_header\r\n"):
            end = head.find(marker)
            if end >= 0:
                data_offset = end + len(marker)
                break
        if end >= 0 or len(head) < window:
            break
    if end < 0:
        raise PlyFormatError("no 'end_header' line in the first 1 MiB")
    try:
        text = head[:end].decode("ascii")
    except UnicodeDecodeError:
        raise PlyFormatError("the header is not ASCII text") from None
    lines = [ln.strip() for ln in text.splitlines()[1:]]
    encoding = None
    comments: list[str] = []
    obj_info: dict[str, str] = {}
    elements: list[tuple[str, int, list[PlyProperty]]] = []
    order = ""
    for i, line in enumerate(lines, start=2):
        if not line:
            continue
        words = line.split()
        key = words[0]
        if key == "format":
            if len(words) != 3 or words[1] not in ENCODINGS:
                raise PlyFormatError(f"header line {i}: unknown format {line!r}")
            if words[2] not in ("1.0", "1"):
                raise PlyFormatError(f"header line {i}: unsupported PLY version {words[2]!r}")
            encoding = words[1]
            order = ENCODINGS[encoding] or "<"
        elif key == "comment":
            comments.append(line[len("comment") :].strip())
        elif key == "obj_info":
            parts = line.split(None, 2)
            if len(parts) == 3:
                obj_info[parts[1]] = parts[2]
            elif len(parts) == 2:
                obj_info[parts[1]] = ""
        elif key == "element":
            if len(words) != 3:
                raise PlyFormatError(f"header line {i}: malformed element line {line!r}")
            try:
                count = int(words[2])
            except ValueError:
                raise PlyFormatError(
                    f"header line {i}: element count {words[2]!r} is not an integer"
                ) from None
            if count < 0:
                raise PlyFormatError(f"header line {i}: negative element count {count}")
            elements.append((words[1], count, []))
        elif key == "property":
            if not elements:
                raise PlyFormatError(f"header line {i}: property before any element")
            if encoding is None:
                raise PlyFormatError(f"header line {i}: property before the format line")
            elements[-1][2].append(_parse_property(words, i, order))
        else:
            raise PlyFormatError(f"header line {i}: unknown keyword {key!r}")
    if encoding is None:
        raise PlyFormatError("no 'format' line in the header")
    names = [e[0] for e in elements]
    if len(set(names)) != len(names):
        raise PlyFormatError("an element name appears twice in the header")
    elems = []
    for name, count, props in elements:
        pnames = [p.name for p in props]
        if len(set(pnames)) != len(pnames):
            raise PlyFormatError(f"element {name!r} declares a property twice")
        elems.append(PlyElement(name, count, tuple(props)))
    return PlyHeader(encoding, tuple(elems), data_offset, tuple(comments), obj_info)


def _parse_property(words: list[str], line_no: int, order: str) -> PlyProperty:
    def dtype_of(name: str) -> np.dtype:
        if name not in PLY_TYPES:
            raise PlyFormatError(f"header line {line_no}: unsupported property type {name!r}")
        return np.dtype(order + PLY_TYPES[name])

    if len(words) >= 2 and words[1] == "list":
        if len(words) != 5:
            raise PlyFormatError(f"header line {line_no}: malformed list property")
        count_dtype = dtype_of(words[2])
        if count_dtype.kind == "f":
            raise PlyFormatError(f"header line {line_no}: list count type must be an integer")
        return PlyProperty(words[4], dtype_of(words[3]), count_dtype)
    if len(words) != 3:
        raise PlyFormatError(f"header line {line_no}: malformed property line")
    return PlyProperty(words[2], dtype_of(words[1]))


# --------------------------------------------------------------------------- binary layout


def walk_binary_element(
    buf_u8: np.ndarray, start: int, elem: PlyElement
) -> tuple[int, np.ndarray | None]:
    """End offset of a binary element starting at ``start``; record starts if it has a list.

    Fixed-size elements end at ``start + count * itemsize``. An element with one list
    property (``range_grid``, ``face``) is walked with :func:`tokens.orbit`: a record
    at ``p`` ends at ``p + a + c + n(p) * s + b`` (fixed bytes before / after the
    list, count size, item size). Elements with several lists are not supported.
    """
    if elem.is_fixed:
        return start + elem.count * elem.record_dtype().itemsize, None
    lists = [i for i, p in enumerate(elem.props) if p.is_list]
    if len(lists) > 1:
        raise PlyFormatError(f"element {elem.name!r} has several list properties (unsupported)")
    k = lists[0]
    before = sum(p.dtype.itemsize for p in elem.props[:k])
    after = sum(p.dtype.itemsize for p in elem.props[k + 1 :])
    lp = elem.props[k]
    assert lp.count_dtype is not None
    csize, isize = lp.count_dtype.itemsize, lp.dtype.itemsize
    if elem.count == 0:
        return start, np.zeros(0, dtype=np.int64)
    total = buf_u8.size
    head = before + csize  # bytes needed to read the count

    uniform = _uniform_records(buf_u8, start, elem.count, before, lp.count_dtype, isize, after)
    if uniform is not None:  # every list the same length (triangle meshes): one gather
        return uniform

    def step(lo: int, hi: int) -> np.ndarray:
        # a record at p needs head bytes to read its count; one that cannot is marked
        # as running past the end
        pos = np.arange(lo, hi, dtype=np.int64)
        out = np.full(hi - lo, total + 1, dtype=np.int64)
        ok_hi = min(hi, total - head + 1)
        if ok_hi > lo:
            m = ok_hi - lo
            counts = np.ndarray(
                (m,), dtype=lp.count_dtype, buffer=buf_u8, offset=lo + before, strides=(1,)
            ).astype(np.int64)
            counts[counts < 0] = total  # a negative count overruns
            out[:m] = pos[:m] + head + counts * isize + after
        return out

    starts, end = orbit(step, start, total, max_records=elem.count)
    if starts.size < elem.count:
        raise PlyFormatError(
            f"element {elem.name!r}: truncated, {starts.size} of {elem.count} records present"
        )
    if end > total:
        raise PlyFormatError(f"element {elem.name!r}: truncated, the last record runs past the end")
    return end, starts


def _uniform_records(u8, start, count, before, count_dtype, isize, after):
    """(end, starts) if all ``count`` records have the first record's list length."""
    total = u8.size
    head = before + count_dtype.itemsize
    if start + head > total:
        return None
    c0 = int(np.frombuffer(u8, dtype=count_dtype, count=1, offset=start + before)[0])
    if c0 < 0:
        return None
    stride = head + c0 * isize + after
    end = start + count * stride
    if end > total:
        return None
    starts = start + stride * np.arange(count, dtype=np.int64)
    pos = starts + before
    raw = u8[pos[:, None] + np.arange(count_dtype.itemsize)]
    counts = raw.copy().view(count_dtype).reshape(-1)
    if not (counts == c0).all():
        return None
    return end, starts
