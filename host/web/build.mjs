// Bundle three.js (the version package-lock.json pins) into the Python package's static folder.
// Run by `make view-bundle`; the output is committed so that a pip install needs no node and the
// page loads nothing from the network. The first line names the bundled versions: the test
// tests/view/test_bundle.py checks it against package-lock.json (must match).
import { readFileSync } from "node:fs";
import { build } from "esbuild";

const version = (name) => JSON.parse(readFileSync(`node_modules/${name}/package.json`, "utf8")).version;
await build({
  entryPoints: ["entry.js"],
  bundle: true,
  minify: true,
  format: "iife",
  globalName: "THREEBUNDLE",
  legalComments: "eof",
  banner: { js: `/* magloc view bundle: three@${version("three")} esbuild@${version("esbuild")} */` },
  outfile: "../src/magloc/view/static/three.bundle.js",
});
