// Bundles teleop-mcap (teleop_mcap.mjs with @mcap/core, @foxglove/rosmsg2-serialization, yaml)
// into one CommonJS file for node (its CommonJS dependencies require node built-ins): node build.mjs OUT_FILE. Run by the CMake target teleop-mcap after
// npm ci; no network at run time.
import { build } from "esbuild";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error("usage: node build.mjs OUT_FILE");
  process.exit(2);
}
await build({
  entryPoints: [join(here, "teleop_mcap.mjs")],
  bundle: true,
  platform: "node",
  format: "cjs",
  target: "node18",
  outfile: out,
  logLevel: "warning",
});
