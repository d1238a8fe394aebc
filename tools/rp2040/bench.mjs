// The emulated-RP2040 bench: the real MicroPython rp2 port (a UF2 the user supplies) on rp2040js, an
// instruction-level RP2040 whose clock advances with the executed instructions at 125 MHz, with the
// board's filesystem from a LittleFS2 image and the I2C0 bus answered by the project's one chip emulator
// (host/src/magloc/vboard/mp/emu.py), run by the 32-bit MicroPython (WebAssembly port) in this same process.
//
//   node tools/rp2040/bench.mjs --uf2 FIRMWARE.uf2 --bootrom BOOTROM --fs FS.img --py DIR [--py DIR]...
//        --config CONFIG.json --ms N [--out USB.bin] [--input FILE --input-at-ms T]
//
// --uf2       MicroPython for RPI_PICO (v1.28.0 is what docs/hardware.md describes); never in the repository.
// --bootrom   the RP2040 B1 bootrom: a 16 KB binary, or rp2040js's own demo/bootrom.ts (its Uint32Array text).
// --fs        LittleFS2 image of the board's filesystem (tools/rp2040/lfs_image.py writes one), loaded at
//             flash offset 0xA0000: rp2040js does not emulate flash writes, so nothing can be copied in.
// --py        directories copied into the WebAssembly port's file system and put on its sys.path: the chip
//             emulator (emu.py), the firmware's config.py (the config is validated as on the board) and
//             tools/rp2040/i2c_device.py.
// --config    the board's config.json (the emulated world comes from its "vboard" key, as on the virtual board).
// --ms        emulated run time.
// --out       the USB CDC bytes the board sent (default: not kept).
// --input     bytes for the board's USB input, sent from emulated time --input-at-ms on. rp2040js takes host
//             input through a 512-byte FIFO that silently drops the rest, so they go in 64-byte chunks,
//             one chunk per emulated millisecond.
//
// Bus time: rp2040js's I2C peripheral completes a transfer the moment the device answers. Here every event
// is answered only after its time on a real bus at the configured clock (9 SCL clocks a byte with its ACK,
// one for START / repeated START and one for STOP, the same count emu.py's VirtualI2C uses), so the
// firmware waits for the bus exactly as it would on a Pico. The chip emulator sees the RP2040's clock.
//
// Prints one JSON line at the end: emulated and wall time, bus statistics, bytes out.
import fs from "node:fs";
import path from "node:path";
import { loadMicroPython } from "@micropython/micropython-webassembly-pyscript";
import { Simulator, USBCDC, ConsoleLogger, LogLevel } from "rp2040js";

const FS_OFFSET = 0xa0000; // must match tools/rp2040/lfs_image.py (RPI_PICO: 2 MB flash, 1408 KB filesystem)
const UF2_MAGIC0 = 0x0a324655;
const UF2_MAGIC1 = 0x9e5d5157;
const FLASH_BASE = 0x10000000;

function parseArgs(argv) {
  const a = { py: [], ms: 1000, inputAtMs: 0 };
  while (argv.length) {
    const k = argv.shift();
    const v = argv.shift();
    if (v === undefined) throw new Error(`${k} needs a value`);
    if (k === "--uf2") a.uf2 = v;
    else if (k === "--bootrom") a.bootrom = v;
    else if (k === "--fs") a.fs = v;
    else if (k === "--py") a.py.push(path.resolve(v));
    else if (k === "--config") a.config = path.resolve(v);
    else if (k === "--ms") a.ms = Number(v);
    else if (k === "--out") a.out = v;
    else if (k === "--input") a.input = v;
    else if (k === "--input-at-ms") a.inputAtMs = Number(v);
    else throw new Error(`unknown option ${k}`);
  }
  for (const k of ["uf2", "bootrom", "fs", "config"]) if (!a[k]) throw new Error(`--${k} is required`);
  return a;
}

function readBootrom(file) {
  const raw = fs.readFileSync(file);
  if (raw.length === 16384) return new Uint32Array(raw.buffer, raw.byteOffset, 4096);
  // rp2040js's demo/bootrom.ts: "export const bootromB1 = new Uint32Array([0x..., ...])"
  const text = raw.toString("latin1");
  const body = text.slice(text.indexOf("["), text.lastIndexOf("]"));
  const words = body.match(/0x[0-9a-fA-F]+/g) || [];
  if (words.length !== 4096) {
    throw new Error(`${file}: not an RP2040 bootrom (want 16384 bytes, or the 4096 words of rp2040js's bootrom.ts)`);
  }
  return Uint32Array.from(words, (w) => Number(w));
}

function loadUF2(file, mcu) {
  const data = fs.readFileSync(file);
  let blocks = 0;
  for (let off = 0; off + 512 <= data.length; off += 512) {
    const v = new DataView(data.buffer, data.byteOffset + off, 512);
    if (v.getUint32(0, true) !== UF2_MAGIC0 || v.getUint32(4, true) !== UF2_MAGIC1) continue;
    const addr = v.getUint32(12, true);
    const size = v.getUint32(16, true);
    if (addr < FLASH_BASE || addr + size > FLASH_BASE + mcu.flash.length) continue;
    mcu.flash.set(data.subarray(off + 32, off + 32 + size), addr - FLASH_BASE);
    blocks++;
  }
  if (!blocks) throw new Error(`${file}: no UF2 blocks for the RP2040's flash`);
  return blocks;
}

const args = parseArgs(process.argv.slice(2));
const cfgText = fs.readFileSync(args.config, "utf8");
const freq = (JSON.parse(cfgText).i2c || {}).freq || 400000;
const nsPerClock = 1e9 / freq;

// --- the chip emulator, in the 32-bit MicroPython --------------------------------------------------------
const mp = await loadMicroPython({ heapsize: 4 * 1024 * 1024, stdout: (b) => process.stderr.write(b) });
function mkdirs(p) {
  let cur = "";
  for (const part of p.split("/").filter(Boolean)) {
    cur += "/" + part;
    try {
      mp.FS.mkdir(cur);
    } catch {
      // exists
    }
  }
}
for (const d of args.py) {
  mkdirs(d);
  for (const name of fs.readdirSync(d)) {
    const p = path.join(d, name);
    if (name.endsWith(".py") && fs.statSync(p).isFile()) mp.FS.writeFile(p, fs.readFileSync(p));
  }
}
mkdirs("/cfg");
mp.FS.writeFile("/cfg/config.json", cfgText);
mp.runPython(
  `import sys\nsys.path[:0] = ${JSON.stringify(args.py)}\nimport i2c_device\ndev = i2c_device.ByteDevice("/cfg/config.json")`,
);
const dev = mp.globals.get("dev");
const devStart = dev.start;
const devConnect = dev.connect;
const devWrite = dev.write_byte;
const devRead = dev.read_byte;
const devStop = dev.stop;

// --- the RP2040 --------------------------------------------------------------------------------------------
const sim = new Simulator();
const mcu = sim.rp2040;
mcu.logger = new ConsoleLogger(LogLevel.Error);
mcu.loadBootrom(readBootrom(args.bootrom));
loadUF2(args.uf2, mcu);
mcu.flash.set(fs.readFileSync(args.fs), FS_OFFSET);
const clock = sim.clock;
const usMod = () => Math.floor(clock.nanos / 1000) % 0x40000000; // the emulator's µs ticks (mod 2**30)

const stats = { starts: 0, bytes: 0, nacks: 0, busNs: 0 };
const i2c = mcu.i2c[0];
function after(clocks, fn) {
  const ns = clocks * nsPerClock;
  stats.busNs += ns;
  clock.createAlarm(fn).schedule(ns);
}
i2c.onStart = (repeated) => {
  stats.starts++;
  devStart(usMod(), repeated);
  after(1, () => i2c.completeStart());
};
i2c.onConnect = (address, mode) => {
  stats.bytes++;
  const ack = devConnect(usMod(), address, mode === 1);
  if (!ack) stats.nacks++;
  after(9, () => i2c.completeConnect(!!ack));
};
i2c.onWriteByte = (value) => {
  stats.bytes++;
  const ack = devWrite(usMod(), value);
  if (!ack) stats.nacks++;
  after(9, () => i2c.completeWrite(!!ack));
};
i2c.onReadByte = (ack) => {
  stats.bytes++;
  const v = devRead(usMod());
  after(9, () => i2c.completeRead(v));
};
i2c.onStop = () => {
  devStop(usMod());
  after(1, () => i2c.completeStop());
};

const cdc = new USBCDC(mcu.usbCtrl);
let connectedAtNs = -1;
cdc.onDeviceConnected = () => {
  connectedAtNs = clock.nanos;
};
const out = [];
let outBytes = 0;
cdc.onSerialData = (b) => {
  out.push(Buffer.from(b));
  outBytes += b.length;
};
const input = args.input ? fs.readFileSync(args.input) : Buffer.alloc(0);
let inputPos = 0;
const inputAt = args.inputAtMs * 1e6;
let nextInputNs = inputAt;

// main.py reads its escape pin (GP15, pulled up on a board) at boot: rp2040js models no pull-ups, so the
// pin is driven high here, as the pull-up would hold it with nothing connected.
mcu.gpio[15].setInputValue(true);
mcu.core.PC = FLASH_BASE;
const endNs = args.ms * 1e6;
const cycleNs = 1e9 / 125e6;
const wall0 = Date.now();
const core = mcu.core;
while (clock.nanos < endNs) {
  for (let i = 0; i < 200000; i++) {
    if (core.waiting) {
      const dt = clock.nanosToNextAlarm;
      clock.tick(dt > 0 ? dt : cycleNs);
    } else {
      clock.tick(core.executeInstruction() * cycleNs);
    }
  }
  if (inputPos < input.length && clock.nanos >= nextInputNs) {
    const end = Math.min(input.length, inputPos + 64);
    for (; inputPos < end; inputPos++) cdc.sendSerialByte(input[inputPos]);
    nextInputNs = clock.nanos + 1e6;
  }
}
if (args.out) fs.writeFileSync(args.out, Buffer.concat(out));
process.stdout.write(
  JSON.stringify({
    emulated_ms: clock.nanos / 1e6,
    wall_s: (Date.now() - wall0) / 1000,
    i2c_starts: stats.starts,
    i2c_bytes: stats.bytes,
    i2c_nacks: stats.nacks,
    bus_ms: stats.busNs / 1e6,
    usb_bytes_out: outBytes,
    input_sent: inputPos,
    usb_connected_ms: connectedAtNs / 1e6,
  }) + "\n",
);
process.exit(0);
