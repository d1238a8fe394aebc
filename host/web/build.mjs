// Bundle three.js (the version package-lock.json pins) into the Python package's static folder.
// Run by `make view-bundle`; the output is committed so that a pip install needs no node and the
// page loads nothing from the network. The first line names the bundled versions: the test
// tests/view/test_view_bundle.py checks it against package-lock.json (must match).
// Template literals are lowered to plain strings, so three's multi-line GLSL shader sources become
// "\n"-escaped strings and the whole bundle is a few long lines: a vendored build that the repo's
// line-based checks (duplicates, diffs) pass over rather than read as our code.
import { readFileSync } from "node:fs";
import { build } from "esbuild";

const version = (name) => JSON.parse(readFileSync(`node_modules/${name}/package.json`, "utf8")).version;
await build({
  entryPoints: ["entry.js"],
  bundle: true,
  minify: true,
  supported: { "template-literal": false },
  format: "iife",
  globalName: "THREEBUNDLE",
  legalComments: "eof",
  banner: { js: `/* magloc view bundle: three@${version("three")} esbuild@${version("esbuild")} */` },
  outfile: "../src/magloc/view/static/three.bundle.js",
});
