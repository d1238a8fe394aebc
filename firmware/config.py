"""config.json: load and validate (schema in firmware/README.md, "config.json").

``validate(d)`` returns a normalised dict or raises ValueError whose message names the key
and the value refused (it becomes the text of a CONFIG_REJECTED / SET_REJECTED event, so it
is kept under 64 bytes). Nothing here touches hardware.
"""

import json

from mlx90393 import osr_df_allowed

_DEFAULTS = {
    "i2c": {"id": 0, "scl": 5, "sda": 4, "freq": 400000},
    "muxes": [],
    "mlx": {"gain_sel": 7, "res": [0, 0, 0], "osr": 0, "dig_filt": 2, "osr2": 0, "burst": False},
    "filter": 1,
    "period_us": 0,
    "retry_every": 50,
    "retries": 1,
    "watchdog_ms": 0,
    "board": None,
    "tconv_margin_us": 0,
    "reset_wait_us": 2000,
    "remeasure_every": 1000,
    "mux_reset_pin": None,
    "temp_every": 100,
}


def _bad(key, val):
    s = repr(val)
    if len(s) > 24:
        s = s[:21] + "..."
    raise ValueError("bad %s: %s" % (key, s))


def _is_int(v):
    # bool is a subclass of int, and 112.0 == 112: both would pass a bare range or `in` test and
    # fail later in a driver (TypeError in a bus call), after the board left the idle state.
    return isinstance(v, int) and not isinstance(v, bool)


def _int(d, key, lo, hi, name=None):
    v = d[key]
    if not _is_int(v) or not lo <= v <= hi:
        _bad(name or key, v)
    return v


def _res(v):
    if _is_int(v):
        v = [v, v, v]
    if not isinstance(v, list) or len(v) != 3:
        _bad("res", v)
    for r in v:
        if not _is_int(r) or not 0 <= r <= 3:
            _bad("res", v)
    # HELLO's lsb_ut has one X/Y value (SPEC §3.1), so RES_X and RES_Y must agree.
    if v[0] != v[1]:
        _bad("res (x != y)", v)
    return list(v)


def validate_mlx(m):
    """Validate an "mlx" map (also used for SET). Returns a new dict."""
    if not isinstance(m, dict):
        _bad("mlx", m)
    out = dict(_DEFAULTS["mlx"])
    for k in m:
        if k not in out:
            _bad("mlx key", k)
        out[k] = m[k]
    _int(out, "gain_sel", 0, 7)
    out["res"] = _res(out["res"])
    _int(out, "osr", 0, 3)
    _int(out, "dig_filt", 0, 7)
    _int(out, "osr2", 0, 3)
    if not isinstance(out["burst"], bool):
        _bad("burst", out["burst"])
    if not osr_df_allowed(out["osr"], out["dig_filt"]):
        _bad("osr/dig_filt", [out["osr"], out["dig_filt"]])
    return out


def validate(d):
    if not isinstance(d, dict):
        _bad("config", d)
    for k in d:
        if k not in _DEFAULTS and k not in ("sensors", "vboard"):
            _bad("key", k)
    c = {}
    for k in _DEFAULTS:
        v = d.get(k, _DEFAULTS[k])
        c[k] = v
    i2c = c["i2c"]
    if not isinstance(i2c, dict):
        _bad("i2c", i2c)
    for k in i2c:
        if k not in _DEFAULTS["i2c"]:
            _bad("i2c key", k)
    tmp = dict(_DEFAULTS["i2c"])
    tmp.update(i2c)
    i2c = tmp
    for k in ("id", "scl", "sda"):
        _int(i2c, k, 0, 63, "i2c." + k)
    # The MLX90393 and TCA9548A are Fast-mode parts: 400 kHz at most (docs/hardware.md §9, §10).
    _int(i2c, "freq", 10000, 400000, "i2c.freq")
    c["i2c"] = i2c
    muxes = c["muxes"]
    if not isinstance(muxes, list) or len(muxes) > 8:
        _bad("muxes", muxes)
    for a in muxes:
        if not _is_int(a) or not 0x70 <= a <= 0x77 or muxes.count(a) > 1:
            _bad("muxes", muxes)
    sensors = d.get("sensors")
    if not isinstance(sensors, list) or not 1 <= len(sensors) <= 255:
        _bad("sensors", sensors)
    ids = {}
    where = {}
    out = []
    for s in sensors:
        if not isinstance(s, dict):
            _bad("sensor", s)
        for k in s:
            if k not in ("id", "mux", "channel", "address"):
                _bad("sensor key", k)
        tmp = {"mux": 0, "channel": 0}
        tmp.update(s)
        s = tmp
        if "id" not in s or "address" not in s:
            _bad("sensor", s)
        sid = _int(s, "id", 0, 65535, "sensor id")
        if sid in ids:
            _bad("duplicate sensor id", sid)
        ids[sid] = 1
        mux = s["mux"]
        if not _is_int(mux) or (mux != 0 and mux not in muxes):
            _bad("sensor mux", mux)
        ch = _int(s, "channel", 0, 7, "sensor channel")
        if mux == 0 and ch != 0:
            _bad("channel without mux", ch)
        addr = _int(s, "address", 0x08, 0x77, "sensor address")
        if 0x70 <= addr <= 0x77 and addr in muxes:
            _bad("sensor address = mux", addr)
        key = (mux, ch, addr)
        if key in where:
            _bad("two sensors at", [mux, ch, addr])
        where[key] = 1
        out.append((sid, mux, ch, addr))
    c["sensors"] = out
    c["mlx"] = validate_mlx(c["mlx"])
    _int(c, "filter", 1, 64)
    _int(c, "period_us", 0, 10000000)
    _int(c, "retry_every", 1, 100000)
    _int(c, "retries", 0, 5)
    _int(c, "watchdog_ms", 0, 8388)  # RP2040 WDT maximum is 8.3 s
    _int(c, "tconv_margin_us", 0, 100000)
    _int(c, "reset_wait_us", 0, 100000)
    _int(c, "remeasure_every", 0, 1000000)
    _int(c, "temp_every", 0, 100000)  # cycles between temperature readings (TEMP frames), 0 = none
    if c["mux_reset_pin"] is not None:
        _int(c, "mux_reset_pin", 0, 63)  # the GPIO wired to every TCA9548A's RESET (busclear.py)
    b = c["board"]
    if b is not None and (not isinstance(b, str) or len(b) > 32):
        _bad("board", b)
    c["vboard"] = d.get("vboard")
    return c


def load(path="config.json"):
    """Read and validate a config file. Raises OSError (no file) or ValueError (bad content)."""
    with open(path) as f:
        text = f.read()
    try:
        d = json.loads(text)
    except ValueError:
        raise ValueError("config.json is not valid JSON") from None
    return validate(d)


def validate_set(cfg, changes):
    """Apply a SET's changes (SPEC §4) to a copy of cfg. Returns (new_cfg, sensor_settings_changed)."""
    if not isinstance(changes, dict):
        _bad("changes", changes)
    new = dict(cfg)
    mlx = dict(cfg["mlx"])
    mlx_changed = False
    for k in changes:
        v = changes[k]
        if k == "filter":
            new["filter"] = v
            _int(new, "filter", 1, 64)
        elif k == "period_us":
            new["period_us"] = v
            _int(new, "period_us", 0, 10000000)
        elif k in ("gain_sel", "res", "osr", "dig_filt", "osr2"):
            mlx[k] = v
            mlx_changed = True
        else:
            _bad("key", k)
    if mlx_changed:
        new["mlx"] = validate_mlx(mlx)
    return new, mlx_changed
