"""The scan passes on the RP2040's own I2C controller (a DesignWare DW_apb_i2c), driven from viper.

A plan (passes.py) of 25 ops per pass through machine.I2C costs about 31 µs of C and far more of interpreter
per op on an RP2040, more than the bus time itself; here one viper call runs the whole plan, and the core
only waits for the bus. Same plan, same results, same retries as passes.BusEngine, which every other port
uses; main.py picks this one on rp2 only. machine.I2C still does everything else (start-up, registers,
recovery) on the same controller: it sets the controller up (pins, clock, IC_CON) and leaves it enabled,
and each of its transfers, like each op here, disables it, sets the target, enables it.

The registers (RP2040 datasheet §4.3.17, I2C0 at 0x40044000, I2C1 at 0x40048000; word index = offset / 4):
IC_TAR 0x04, IC_DATA_CMD 0x10 (bit 8 CMD = read, bit 9 STOP, bit 10 RESTART), IC_RAW_INTR_STAT 0x34
(bit 6 TX_ABRT: NACK or lost arbitration, bit 9 STOP_DET), IC_CLR_TX_ABRT 0x54 and IC_CLR_STOP_DET 0x60
(cleared by a read), IC_ENABLE 0x6c (bit 0 ENABLE, bit 1 ABORT), IC_RXFLR 0x78. IC_TAR can only change
while the controller is disabled. The TX FIFO holds 16 entries: an op's bytes (at most 10) all go in at
once. The timer's TIMERAWL (0x40054028) gives the µs stamps (ticks_us is it modulo 2**30).

An op ends at STOP_DET, which the controller also raises after an abort (it sends STOP itself). An op that
does not end within ``timeout_us`` (a held SCL or SDA: the bus is stuck) is aborted and reported as
passes.TIMEOUT; machine.I2C's own default timeout is 50 ms, the same here.
"""

import micropython

# ruff: noqa: F821  (ptr8, ptr32 are viper types, known to the MicroPython compiler only)


class Engine:
    def __init__(self, i2c_id, timeout_us=50000):
        if i2c_id not in (0, 1):
            raise ValueError("RP2040 I2C id must be 0 or 1")
        self.i2c_id = i2c_id
        self.timeout_us = timeout_us

    def bind(self, ctx):
        pass  # run() gets the context's bytearray: nothing to prepare

    @micropython.viper
    def run(self, buf: ptr8, tm: ptr32, which: int) -> int:
        # Addresses above 2**30 are built from halves: a literal that large is a long-int object.
        r = ptr32(((uint(0x4004) << 16) | uint(0x4000)) + (uint(self.i2c_id) << 14))
        tmr = ptr32((uint(0x4005) << 16) | uint(0x4028))
        tmo = int(self.timeout_us)
        n = int(buf[2])
        m = 3 * n
        res = 8 + 8 * m  # the context layout of passes.py
        rx = res + m
        hl = rx + 10 * n  # rx: 10 bytes per sensor (passes.RX)
        gate = hl + n if which and not int(buf[4]) & 1 else hl
        tb = 1 if int(buf[4]) & 2 else 0  # passes.F_TEMP: zyxt's T bit on every command, RM reads 9 bytes
        j = 8 + 4 * m if which else 8
        retries = int(buf[3])
        n_ops = int(buf[0]) | (int(buf[1]) << 8)
        fails = 0
        routed = 1
        k = 0
        # The split (passes.Context.split): return right after issuing op split, its bytes on the bus, so the caller
        # works meanwhile; called again (buf[7] set), it picks that op up where it left it, its start time in tm.
        split = int(buf[6]) - 1
        resume = int(buf[7])
        if resume:
            k = split
            j += 4 * k
        while k < n_ops:
            si = int(buf[j + 3])
            if si != 255 and (not buf[gate + si] or not routed):
                buf[res + k] = 3  # passes.SKIP: gated off, or its mux write failed (it would reach the wrong chip)
                k += 1
                j += 4
                continue
            a = int(buf[j])
            out = int(buf[j + 1])
            nrd = int(buf[j + 2])
            if si != 255 and tb:
                out |= 1
                if nrd > 1:
                    nrd += 2
            b = rx + 10 * si
            left = retries
            once = 1 - resume  # split here at most once
            while True:
                if resume:
                    resume = 0
                    buf[7] = 0
                    t0 = int(tm[k])  # op k is on the bus since the first call
                else:
                    r[27] = 0  # IC_ENABLE: off, to set the target
                    r[1] = a  # IC_TAR
                    r[27] = 1
                    r[24]  # IC_CLR_STOP_DET (a read clears it)
                    r[21]  # IC_CLR_TX_ABRT
                    if nrd == 0:
                        r[4] = out | 0x200  # one byte, STOP
                    else:
                        r[4] = out  # the command byte, then a repeated START and nrd reads, the last with STOP
                        i = 0
                        while i < nrd:
                            c = 0x100
                            if i == 0:
                                c |= 0x400
                            if i == nrd - 1:
                                c |= 0x200
                            r[4] = c
                            i += 1
                    t0 = int(tmr[0])
                    if k == split and once:
                        tm[k] = t0
                        buf[7] = 1
                        return fails  # its answer waits in the RX FIFO (16 entries; an op reads 9 at most)
                once = 0
                got = 0
                code = 0
                while True:
                    raw = int(r[13])  # IC_RAW_INTR_STAT, read before the FIFO: at STOP_DET every byte is in it
                    while got < nrd and r[30]:
                        buf[b + got] = r[4] & 0xFF
                        got += 1
                    if raw & 0x200:
                        break
                    if int(tmr[0]) - t0 > tmo:
                        code = 2  # passes.TIMEOUT
                        break
                if code == 2:
                    # Abort the transfer (the controller sends STOP when it can), then leave it disabled;
                    # the next op or machine.I2C transfer enables it again.
                    r[27] = 3
                    t0 = int(tmr[0])
                    while r[27] & 2 and int(tmr[0]) - t0 < 1000:
                        pass
                    r[27] = 0
                elif raw & 0x40 or got < nrd:
                    r[21]
                    code = 1  # passes.FAIL: NACK
                if code == 0 or left <= 0 or code == 2:
                    break
                left -= 1
            buf[res + k] = code
            if code:
                fails += 1
                if si == 255:
                    routed = 0
            elif si == 255:
                routed = 1
            tm[k] = int(tmr[0]) & 0x3FFFFFFF
            k += 1
            j += 4
            if code == 2:
                # the bus is stuck: the pass ends here (every later op SKIP), as in passes.BusEngine
                while k < n_ops:
                    buf[res + k] = 3
                    k += 1
        return fails
