// Run a MicroPython script on a 32-bit interpreter: the WebAssembly port (npm package
// @micropython/micropython-webassembly-pyscript, installed by `make test` via `npm ci`).
// On it, as on an RP2040 or ESP32-S3, sys.maxsize is 2**31 - 1: a small int holds 31 bits, and any
// value of 2**30 or more is a heap-allocated long int. The unix port (64-bit) hides that.
//
//   node tools/mp32.mjs [--heap 160k] [--dir HOSTDIR]... [--cwd VFSDIR] SCRIPT.py [ARGS...]
//
// Every --dir is copied (its regular files, not recursively) into the virtual file system at the
// same absolute path and put on sys.path in the order given, before the script's own directory.
// sys.argv = [SCRIPT.py, ARGS...]. The script's stdout goes to stdout, tracebacks to stderr (exit 1).
// After the script, one line "mp32: heap_total=N heap_used=M" goes to stderr: N is the GC heap size
// after the run. The port grows its heap on demand ("split heap"), so N > the --heap size means the
// script did not fit in that heap.
//
// The port collects garbage only between top-level calls (inside a running script gc.collect() frees
// nothing, so garbage piles up and the heap grows): gc.mem_alloc() differences inside a script are
// therefore total bytes allocated, which is what the allocation benchmark wants. For the peak heap,
//   node tools/mp32.mjs --heap 160k --dir D --import-steps mod1,mod2,... SCRIPT.py
// imports the modules one top-level call each, collecting in between, then runs SCRIPT.py, and prints
// one JSON line {"steps": [[name, live_before, allocated]...], "peak": max(live_before + allocated)}:
// an upper bound of the peak heap, since nothing inside one step is freed.
import fs from "node:fs";
import path from "node:path";
import { loadMicroPython } from "@micropython/micropython-webassembly-pyscript";

function parseSize(s) {
  const m = /^(\d+)([kKmM]?)$/.exec(s);
  if (!m) throw new Error(`bad --heap ${s}`);
  return Number(m[1]) * (m[2] === "" ? 1 : /[kK]/.test(m[2]) ? 1024 : 1024 * 1024);
}

const argv = process.argv.slice(2);
let heap = 1024 * 1024;
const dirs = [];
let cwd = null;
let steps = null;
while (argv.length && argv[0].startsWith("--")) {
  const opt = argv.shift();
  const val = argv.shift();
  if (opt === "--heap") heap = parseSize(val);
  else if (opt === "--dir") dirs.push(path.resolve(val));
  else if (opt === "--cwd") cwd = path.resolve(val);
  else if (opt === "--import-steps") steps = val.split(",").filter(Boolean);
  else {
    process.stderr.write(`mp32: unknown option ${opt}\n`);
    process.exit(2);
  }
}
if (!argv.length) {
  process.stderr.write("usage: node tools/mp32.mjs [--heap N] [--dir D]... [--cwd D] SCRIPT.py [ARGS...]\n");
  process.exit(2);
}
const script = path.resolve(argv.shift());
dirs.push(path.dirname(script));

let capture = null;
const mp = await loadMicroPython({
  heapsize: heap,
  linebuffer: false,
  stdout: (b) => (capture ? capture.push(...b) : process.stdout.write(b)),
  stderr: (b) => process.stderr.write(b),
});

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
for (const d of dirs) {
  mkdirs(d);
  for (const name of fs.readdirSync(d)) {
    const p = path.join(d, name);
    if (fs.statSync(p).isFile()) mp.FS.writeFile(p, fs.readFileSync(p));
  }
}
if (cwd) mkdirs(cwd);

const q = (s) => JSON.stringify(s);
function alloc(code) {
  capture = [];
  mp.runPython(code);
  const v = Number(new TextDecoder().decode(new Uint8Array(capture)).trim());
  capture = null;
  return v;
}
let rc = 0;
const rows = [];
try {
  if (steps) {
    mp.runPython(`import sys, gc\nsys.path[:0] = ${q(dirs)}`);
    for (const name of steps) {
      const before = alloc("gc.collect()\nprint(gc.mem_alloc())");
      const after = alloc(`import ${name}\nprint(gc.mem_alloc())`);
      rows.push([name, before, after - before]);
    }
  }
  mp.runPython(
    [
      "import sys",
      `sys.path[:0] = ${q(dirs)}`,
      `sys.argv[:] = ${q([script, ...argv])}`,
      cwd ? `import os; os.chdir(${q(cwd)})` : "",
      `__name__ = "__main__"`,
      `exec(open(${q(script)}).read())`,
    ].join("\n"),
  );
} catch (e) {
  const msg = String(e.message || e);
  if (!/SystemExit/.test(msg)) {
    process.stderr.write(msg.endsWith("\n") ? msg : msg + "\n");
    rc = 1;
  } else {
    const m = /SystemExit: (\d+)/.exec(msg);
    rc = m ? Number(m[1]) : 0;
  }
}
if (steps) {
  const peak = Math.max(...rows.map((r) => r[1] + r[2]));
  process.stdout.write(JSON.stringify({ steps: rows, peak: peak }) + "\n");
}
capture = [];
mp.runPython("import micropython, gc\ngc.collect()\nmicropython.mem_info()");
const info = new TextDecoder().decode(new Uint8Array(capture));
const m = /total: (\d+), used: (\d+)/.exec(info);
process.stderr.write(`mp32: heap_total=${m ? m[1] : "?"} heap_used=${m ? m[2] : "?"}\n`);
process.exit(rc);
