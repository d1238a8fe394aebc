"""Wire protocol, firmware side: constants, CRC + COBS framing, the DATA frame
buffer, a small msgpack encoder (HELLO/EVENT/ACK) and decoder (commands).

Everything here must match protocol/SPEC.md (section numbers beside each block);
tests/firmware/test_wire.py checks it against host/src/magloc/wire/protocol.py.
Runs under MicroPython and CPython (the same code is exercised by host tests).

Allocation: DataFrame.* and frame_into() allocate nothing; they are the
steady-state path. pack()/unpack() allocate freely: they only run for HELLO,
EVENT, ACK and commands, never once per cycle.
"""

import struct

from compat import const
from crc import crc32_into

# §3, §5: protocol version. Must match protocol/SPEC.md §3.
PROTO_MAJOR = const(1)
PROTO_MINOR = const(3)
# §2.1 size limits.
MAX_BODY = const(4096)
MAX_ENCODED = const(4117)
# §3 frame types.
HELLO = const(0x01)
DATA = const(0x02)
EVENT = const(0x03)
ACK = const(0x04)
TEMP = const(0x05)  # 1.3
START = const(0x10)
STOP = const(0x11)
INFO = const(0x12)
SET = const(0x13)
REPL = const(0x14)
# §3.2.1 sensor status bits. Must match protocol/SPEC.md §3.2.1.
ST_MISSING = const(0x01)
ST_STALE = const(0x02)
ST_SATURATED = const(0x04)
ST_CHIP_ERROR = const(0x08)
ST_RESET = const(0x10)
ST_FILLING = const(0x20)
# §3.3 event codes.
EV_SENSOR_LOST = const(1)
EV_SENSOR_RECOVERED = const(2)
EV_CONFIG_REJECTED = const(3)
EV_WATCHDOG_RESET = const(4)
EV_BAD_COMMAND = const(5)
EV_SET_REJECTED = const(6)
EV_BOOT = const(7)
EV_MUX_ERROR = const(8)
EV_CHIP = const(9)  # 1.2: registers found / read back, first RM status
EV_SCAN = const(10)  # 1.2: start-up bus scan against the config
EV_BUS_STUCK = const(11)  # 1.3: a held bus line, and whether clearing it worked
# §3.5 TEMP: a sensor without a reading this time. Must match protocol/SPEC.md §3.5.
NO_TEMP = const(-32768)
# §3.2: DATA timestamps wrap at 2**30 (MicroPython ticks_us period on 32-bit ports).
TICKS_BITS = const(30)
TICKS_MASK = const(0x3FFFFFFF)

# DATA layout offsets (§3.2 canonical fixed layout). Must match protocol/SPEC.md §3.2.
_OFF_SEQ = const(4)  # 0x98 0x01 0x02 0xce | s3 s2 s1 s0
_OFF_T = const(9)
_OFF_DUR = const(14)
_OFF_DROPS = const(19)
_OFF_STATUS = const(25)  # after 0xc4 N


def _put_u32(buf, off, v):
    # Shifts on a small int, written byte by byte: no struct tuple, no bigint.
    buf[off] = (v >> 24) & 0xFF
    buf[off + 1] = (v >> 16) & 0xFF
    buf[off + 2] = (v >> 8) & 0xFF
    buf[off + 3] = v & 0xFF


def cobs_max(n):
    """Largest COBS encoding of n bytes (one code byte per 254 data bytes, plus one)."""
    return n + n // 254 + 1


def cobs_encode_into(src, n, dst, d0):
    """COBS-encode src[0:n] into dst starting at d0; return the end index.

    Minimal encoding (SPEC §2.1): a full 254-byte group at the very end is not
    followed by an empty group. Allocates nothing.
    """
    code_i = d0
    d = d0 + 1
    code = 1
    i = 0
    while i < n:
        b = src[i]
        i += 1
        if b == 0:
            dst[code_i] = code
            code_i = d
            d += 1
            code = 1
        else:
            dst[d] = b
            d += 1
            code += 1
            if code == 0xFF:
                dst[code_i] = code
                code = 1
                if i == n:
                    # data ended exactly on a full group: no trailing empty group
                    return d
                code_i = d
                d += 1
    dst[code_i] = code
    return d


def head_into(body, size, t_us, dur_us, drops, first, mv):
    """The DATA frame's variable header and its CRC, in one call: seq + 1 (unless ``first``), t_us (mod 2**30),
    dur_us and drops into the body, the CRC-32 after it. ``mv``: a memoryview of body[0:size] (crc.py's
    binascii path needs one). Allocation-free; scan_viper.head_into is the same in viper (one call instead
    of the dozens of interpreter operations this takes, each microseconds on an RP2040)."""
    if not first:
        i = _OFF_SEQ + 3
        while i >= _OFF_SEQ:
            v = body[i] + 1
            if v < 256:
                body[i] = v
                break
            body[i] = 0
            i -= 1
    _put_u32(body, _OFF_T, t_us & TICKS_MASK)
    _put_u32(body, _OFF_DUR, dur_us)
    _put_u32(body, _OFF_DROPS, drops)
    crc32_into(body, size, mv)


def times_into(body, t_us, dur_us, drops):
    """seq + 1, t_us (mod 2**30), dur_us and drops into a DATA body (§3.2). Allocation-free; scan_viper.times_into
    is the same in viper."""
    i = _OFF_SEQ + 3
    while i >= _OFF_SEQ:
        v = body[i] + 1
        if v < 256:
            body[i] = v
            break
        body[i] = 0
        i -= 1
    _put_u32(body, _OFF_T, t_us & TICKS_MASK)
    _put_u32(body, _OFF_DUR, dur_us)
    _put_u32(body, _OFF_DROPS, drops)


def _load_viper():
    # scan_viper.py where a native emitter exists, else None. Tried once here, for passes.py too: a failed
    # import is not remembered, and compiling the module to find out costs heap each time.
    try:
        import scan_viper

        return scan_viper
    except (ImportError, SyntaxError, ValueError):  # no native emitter, or a .mpy for another arch
        return None


scan_viper = _load_viper()
# The viper versions where there are; same bytes (tests/firmware/test_passes.py).
_cobs_fast = scan_viper.cobs_encode_into if scan_viper else cobs_encode_into
_head_fast = scan_viper.head_into if scan_viper else head_into
_times_fast = scan_viper.times_into if scan_viper else times_into


def cobs_decode(data):
    """Decode one COBS frame (no delimiters). Raises ValueError when malformed."""
    out = bytearray()
    i = 0
    n = len(data)
    while i < n:
        code = data[i]
        if code == 0:
            raise ValueError("zero byte")
        i += 1
        end = i + code - 1
        if end > n:
            raise ValueError("cobs overrun")
        out += data[i:end]
        i = end
        if code < 0xFF and i < n:
            out.append(0)
    return out


class DataFrame:
    """The DATA body (§3.2) in its canonical fixed layout, filled in place.

    status and raw are memoryviews into the body; the scanner writes them directly.
    Must match protocol/SPEC.md §3.2.
    """

    def __init__(self, n):
        if not 1 <= n <= 255:
            raise ValueError("N must be 1..255")
        raw_hdr = 2 if 6 * n <= 255 else 3
        size = 23 + 2 + n + raw_hdr + 6 * n  # 167 for N = 20
        # 4 spare bytes after the body hold the CRC, so COBS runs on this buffer directly.
        b = bytearray(size + 4)
        b[0] = 0x98
        b[1] = PROTO_MAJOR
        b[2] = DATA
        for off in (3, 8, 13, 18):
            b[off] = 0xCE
        b[23] = 0xC4
        b[24] = n
        r = 25 + n
        if raw_hdr == 2:
            b[r] = 0xC4
            b[r + 1] = 6 * n
        else:
            b[r] = 0xC5
            b[r + 1] = (6 * n) >> 8
            b[r + 2] = (6 * n) & 0xFF
        self.n = n
        self.size = size
        self.body = b
        self.mv = memoryview(b)
        self.body_mv = self.mv[0:size]
        self.status = self.mv[_OFF_STATUS : _OFF_STATUS + n]
        self.raw_off = r + raw_hdr
        self.raw = self.mv[self.raw_off : self.raw_off + 6 * n]
        self.out = bytearray(cobs_max(size + 4) + 2)
        self.out_mv = memoryview(self.out)
        self._last_n = -1
        self._last_mv = None

    def reset_seq(self):
        b = self.body
        b[4] = b[5] = b[6] = b[7] = 0

    def next_seq(self):
        # u32 increment in place, with carry: seq passes 2**30, which would be a
        # heap-allocated bigint on 32-bit ports if kept as an int.
        b = self.body
        i = 7
        while i >= 4:
            v = b[i] + 1
            if v < 256:
                b[i] = v
                return
            b[i] = 0
            i -= 1

    def seq(self):
        # Tests only: (b[4] << 24) is a long int on 32-bit ports once seq >= 2**30.
        b = self.body
        return (b[4] << 24) | (b[5] << 16) | (b[6] << 8) | b[7]

    def next(self, t_us, dur_us, drops, first):
        """The next cycle's head: seq + 1 (not for the stream's first frame, which keeps seq 0), the times and
        drops; one viper call where there is a native emitter (times_into)."""
        _times_fast(self.body, t_us, dur_us, drops)
        if first:
            b = self.body
            b[4] = b[5] = b[6] = b[7] = 0

    def set_times(self, t_us, dur_us, drops):
        b = self.body
        _put_u32(b, _OFF_T, t_us & TICKS_MASK)
        _put_u32(b, _OFF_DUR, dur_us)
        _put_u32(b, _OFF_DROPS, drops)

    def encode(self):
        """CRC + COBS the current body; return a memoryview of the wire bytes (with delimiters)."""
        n = self.size
        st = self.body
        crc32_into(st, n, self.body_mv)  # no long int on 32-bit ports (crc.py)
        out = self.out
        out[0] = 0
        end = _cobs_fast(st, n + 4, out, 1)
        out[end] = 0
        return self._wire(end + 1)

    def head(self, t_us, dur_us, drops, first):
        """seq + 1 (unless ``first``: the stream's first frame keeps its seq), the times and drops, the CRC
        (head_into). Then ``cobs()`` gives the wire bytes: two calls, so each fits in one bus transfer
        while the next cycle scans (app.py)."""
        _head_fast(self.body, self.size, t_us, dur_us, drops, first, self.body_mv)

    def cobs(self):
        """COBS of the body and its CRC, with both delimiters: the wire bytes as a memoryview."""
        out = self.out
        out[0] = 0
        end = _cobs_fast(self.body, self.size + 4, out, 1)
        out[end] = 0
        return self._wire(end + 1)

    def finish(self, t_us, dur_us, drops, first):
        """``head`` then ``cobs``."""
        _head_fast(self.body, self.size, t_us, dur_us, drops, first, self.body_mv)
        return self.cobs()

    def _wire(self, end):
        if end != self._last_n:
            # A memoryview slice is a heap object: cache it. The length only changes
            # with the COBS overhead, which is constant for N <= 42.
            self._last_n = end
            self._last_mv = self.out_mv[0:end]
        return self._last_mv


class TempFrame:
    """The TEMP body (§3.5) in its canonical fixed layout, filled in place: ``[1, 0x05, seq, temps]``, temps a
    bin of N int16 LE, 0.01 °C (NO_TEMP: no reading). ``encode(seq_src)`` copies the DATA frame's seq (the
    cycle that measured them), CRC + COBS, and returns the wire bytes. Allocation-free.
    Must match protocol/SPEC.md §3.5."""

    def __init__(self, n):
        hdr = 2 if 2 * n <= 255 else 3
        size = 8 + hdr + 2 * n
        b = bytearray(size + 4)
        b[0] = 0x94
        b[1] = PROTO_MAJOR
        b[2] = TEMP
        b[3] = 0xCE
        if hdr == 2:
            b[8] = 0xC4
            b[9] = 2 * n
        else:
            b[8] = 0xC5
            b[9] = (2 * n) >> 8
            b[10] = (2 * n) & 0xFF
        self.n = n
        self.size = size
        self.body = b
        mv = memoryview(b)
        self.body_mv = mv[0:size]
        self.temps = mv[8 + hdr : 8 + hdr + 2 * n]
        self.out = bytearray(cobs_max(size + 4) + 2)
        self.out_mv = memoryview(self.out)
        self._last_n = -1
        self._last_mv = None

    def put(self, i, centi):
        """Sensor i's temperature, 0.01 °C (NO_TEMP: none)."""
        t = self.temps
        t[2 * i] = centi & 0xFF
        t[2 * i + 1] = (centi >> 8) & 0xFF

    def encode(self, data_body):
        b = self.body
        b[4] = data_body[4]  # the DATA frame's seq (wire bytes 4..7, §3.2)
        b[5] = data_body[5]
        b[6] = data_body[6]
        b[7] = data_body[7]
        crc32_into(b, self.size, self.body_mv)
        out = self.out
        out[0] = 0
        end = _cobs_fast(b, self.size + 4, out, 1)
        out[end] = 0
        end += 1
        if end != self._last_n:
            self._last_n = end
            self._last_mv = self.out_mv[0:end]
        return self._last_mv


def frame(body):
    """Frame one body (bytes) for the wire; allocates (non-steady-state frames)."""
    n = len(body)
    st = bytearray(n + 4)
    st[0:n] = body
    crc32_into(st, n, memoryview(st)[0:n])
    out = bytearray(cobs_max(n + 4) + 2)
    end = cobs_encode_into(st, n + 4, out, 1)
    out[end] = 0
    return memoryview(out)[0 : end + 1]


# --- msgpack subset (§3 canonical forms: smallest ints, str, bin, float 32) -------------


class F32:
    """Marks a float to be packed as msgpack float 32 (canonical for lsb_ut, §3.1)."""

    def __init__(self, v):
        self.v = v


def _pack_int(v, out):
    if 0 <= v <= 0x7F:
        out.append(v)
    elif -32 <= v < 0:
        out.append(v & 0xFF)
    elif v >= 0:
        if v <= 0xFF:
            out.append(0xCC)
            out.append(v)
        elif v <= 0xFFFF:
            out += b"\xcd" + struct.pack(">H", v)
        elif v <= 0xFFFFFFFF:
            out += b"\xce" + struct.pack(">I", v)
        else:
            out += b"\xcf" + struct.pack(">Q", v)
    else:
        if v >= -0x80:
            out += b"\xd0" + struct.pack(">b", v)
        elif v >= -0x8000:
            out += b"\xd1" + struct.pack(">h", v)
        elif v >= -0x80000000:
            out += b"\xd2" + struct.pack(">i", v)
        else:
            out += b"\xd3" + struct.pack(">q", v)


def _pack_len(n, fix, fixmax, c8, c16, c32, out):
    if fix is not None and n <= fixmax:
        out.append(fix | n)
    elif c8 is not None and n <= 0xFF:
        out.append(c8)
        out.append(n)
    elif n <= 0xFFFF:
        out += bytes((c16,)) + struct.pack(">H", n)
    else:
        out += bytes((c32,)) + struct.pack(">I", n)


def pack(obj, out):
    """Append the canonical msgpack encoding of obj to bytearray out."""
    if obj is None:
        out.append(0xC0)
    elif obj is True:
        out.append(0xC3)
    elif obj is False:
        out.append(0xC2)
    elif isinstance(obj, int):
        _pack_int(obj, out)
    elif isinstance(obj, F32):
        out += b"\xca" + struct.pack(">f", obj.v)
    elif isinstance(obj, float):
        out += b"\xcb" + struct.pack(">d", obj)
    elif isinstance(obj, str):
        s = obj.encode()
        _pack_len(len(s), 0xA0, 31, 0xD9, 0xDA, 0xDB, out)
        out += s
    elif isinstance(obj, (bytes, bytearray, memoryview)):
        _pack_len(len(obj), None, 0, 0xC4, 0xC5, 0xC6, out)
        out += obj
    elif isinstance(obj, (list, tuple)):
        _pack_len(len(obj), 0x90, 15, None, 0xDC, 0xDD, out)
        for x in obj:
            pack(x, out)
    elif isinstance(obj, dict):
        # Canonical order is the caller's insertion order (dicts keep it on both ports).
        _pack_len(len(obj), 0x80, 15, None, 0xDE, 0xDF, out)
        for k in obj:
            pack(k, out)
            pack(obj[k], out)
    else:
        raise TypeError("cannot pack")
    return out


class Map(list):
    """An ordered msgpack map (list of pairs): MicroPython dict order is not guaranteed."""


def _pack_any(obj, out):
    if isinstance(obj, Map):
        _pack_len(len(obj), 0x80, 15, None, 0xDE, 0xDF, out)
        for k, v in obj:
            _pack_any(k, out)
            _pack_any(v, out)
    elif isinstance(obj, (list, tuple)):
        _pack_len(len(obj), 0x90, 15, None, 0xDC, 0xDD, out)
        for x in obj:
            _pack_any(x, out)
    else:
        pack(obj, out)
    return out


def packb(obj):
    return _pack_any(obj, bytearray())


_FMT = {0xCC: ">B", 0xCD: ">H", 0xCE: ">I", 0xCF: ">Q", 0xD0: ">b", 0xD1: ">h", 0xD2: ">i", 0xD3: ">q"}


def _need(buf, i, k):
    if i + k > len(buf):
        raise ValueError("truncated")


def _uint(buf, i, k):
    # A k-byte big-endian length (str8/16/32, bin8/16/32, array16/32, map16/32) and the index after it.
    _need(buf, i, k)
    return int.from_bytes(bytes(buf[i : i + k]), "big"), i + k


def _count(buf, i, b, fixmax, c16, most, too_long):
    # Element count of an array or map from its type byte b (already read at i - 1): a fix type
    # (b <= fixmax, count in the low nibble) or c16 / c16 + 1 (16- / 32-bit count).
    n, i = (b & 0x0F, i) if b <= fixmax else _uint(buf, i, 2 if b == c16 else 4)
    if n > most:
        raise ValueError(too_long)
    return n, i


def _unpack(buf, i, depth):
    if depth > 8:
        raise ValueError("too deep")
    _need(buf, i, 1)
    b = buf[i]
    i += 1
    if b <= 0x7F:
        return b, i
    if b >= 0xE0:
        return b - 256, i
    if 0xA0 <= b <= 0xBF or b in (0xD9, 0xDA, 0xDB):
        n, i = (b & 0x1F, i) if b <= 0xBF else _uint(buf, i, 1 << (b - 0xD9))
        _need(buf, i, n)
        return str(bytes(buf[i : i + n]), "utf-8"), i + n
    if 0x90 <= b <= 0x9F or b in (0xDC, 0xDD):
        n, i = _count(buf, i, b, 0x9F, 0xDC, 64, "array too long")
        out = []
        for _ in range(n):
            v, i = _unpack(buf, i, depth + 1)
            out.append(v)
        return out, i
    if 0x80 <= b <= 0x8F or b in (0xDE, 0xDF):
        n, i = _count(buf, i, b, 0x8F, 0xDE, 32, "map too long")
        out = {}
        for _ in range(n):
            k_, i = _unpack(buf, i, depth + 1)
            v, i = _unpack(buf, i, depth + 1)
            if not isinstance(k_, (str, int)):
                raise ValueError("bad map key")
            out[k_] = v
        return out, i
    if b == 0xC0:
        return None, i
    if b == 0xC2:
        return False, i
    if b == 0xC3:
        return True, i
    if b in _FMT:
        fmt = _FMT[b]
        k = struct.calcsize(fmt)
        _need(buf, i, k)
        return struct.unpack(fmt, bytes(buf[i : i + k]))[0], i + k
    if b in (0xCA, 0xCB):
        k = 4 if b == 0xCA else 8
        _need(buf, i, k)
        return struct.unpack(">f" if k == 4 else ">d", bytes(buf[i : i + k]))[0], i + k
    if b in (0xC4, 0xC5, 0xC6):
        n, i = _uint(buf, i, 1 << (b - 0xC4))
        _need(buf, i, n)
        return bytes(buf[i : i + n]), i + n
    raise ValueError("bad type byte")


def unpack(buf):
    """Decode exactly one msgpack object from buf (§2.3: trailing bytes are an error)."""
    v, i = _unpack(buf, 0, 0)
    if i != len(buf):
        raise ValueError("trailing bytes")
    return v


def decode_frame(enc):
    """COBS + CRC check of one encoded frame (no delimiters); return the body or raise ValueError."""
    if len(enc) > MAX_ENCODED:
        raise ValueError("oversize")
    dec = cobs_decode(enc)
    if len(dec) < 5:
        raise ValueError("short frame")
    n = len(dec) - 4
    got = bytes(dec[n:])
    crc32_into(dec, n, memoryview(dec)[0:n])
    if dec[n:] != got:
        raise ValueError("crc")
    return bytes(dec[0:n])
